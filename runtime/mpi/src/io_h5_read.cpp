// nrt::mpi::read_h5_share: every rank reads its slice of one output group (restart on any rank
// count). Metadata are read by every rank (small); datasets by hyperslab, collectively.
#include <hdf5.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "nrt/mpi/io.hpp"
#include "src/io_detail.hpp"

namespace nrt::mpi {
namespace {

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id >= 0) close(id);
  }
};

struct Attr {
  bool integer = false, text = false;
  std::vector<double> reals;
  std::vector<std::int64_t> ints;
};

std::map<std::string, Attr> attributes(hid_t group) {
  std::map<std::string, Attr> out;
  auto visit = [](hid_t loc, const char* name, const H5A_info_t*, void* data) -> herr_t {
    Id attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    Id type(H5Aget_type(attr.id), H5Tclose);
    Id space(H5Aget_space(attr.id), H5Sclose);
    const hssize_t count = H5Sget_simple_extent_npoints(space.id);
    if (attr.id < 0 || count < 0 || count > 64) return 0;
    Attr a;
    const H5T_class_t cls = H5Tget_class(type.id);
    if (cls == H5T_STRING) {
      a.text = true;
    } else if (cls == H5T_INTEGER) {
      a.integer = true;
      a.ints.resize(static_cast<std::size_t>(count));
      if (H5Aread(attr.id, H5T_NATIVE_INT64, a.ints.data()) < 0) return 0;
      for (std::int64_t v : a.ints) a.reals.push_back(static_cast<double>(v));
    } else if (cls == H5T_FLOAT) {
      a.reals.resize(static_cast<std::size_t>(count));
      if (H5Aread(attr.id, H5T_NATIVE_DOUBLE, a.reals.data()) < 0) return 0;
    }
    (*static_cast<std::map<std::string, Attr>*>(data))[name] = std::move(a);
    return 0;
  };
  hsize_t idx = 0;
  H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &out);
  return out;
}

bool complete(const std::map<std::string, Attr>& a) {
  const auto it = a.find("__complete");
  return it != a.end() && it->second.integer && it->second.ints.size() == 1 &&
         it->second.ints[0] == 1;
}

/// The last complete step_* group.
std::string last_complete(hid_t file) {
  std::vector<std::string> names;
  auto visit = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    const std::string_view s(name);
    if (s.size() > 5 && s.starts_with("step_") &&
        s.find_first_not_of("0123456789", 5) == std::string_view::npos)
      static_cast<std::vector<std::string>*>(data)->emplace_back(s);
    return 0;
  };
  hsize_t idx = 0;
  H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &names);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    Id g(H5Gopen2(file, it->c_str(), H5P_DEFAULT), H5Gclose);
    if (g.id >= 0 && complete(attributes(g.id))) return *it;
  }
  return {};
}

/// Rows [first, first + count) of a dataset with `width` columns (collective read).
bool read_rows(hid_t group, const std::string& name, hid_t mem_type, hsize_t first, hsize_t count,
               hsize_t width, void* out) {
  Id set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (set.id < 0) return false;
  Id fspace(H5Dget_space(set.id), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(fspace.id);
  const hsize_t start[2] = {first, 0}, cnt[2] = {count, width};
  Id mspace(H5Screate_simple(rank, cnt, nullptr), H5Sclose);
  if (count == 0) {
    H5Sselect_none(fspace.id);
    H5Sselect_none(mspace.id);
  } else {
    H5Sselect_hyperslab(fspace.id, H5S_SELECT_SET, start, nullptr, cnt, nullptr);
  }
  Id xfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(xfer.id, H5FD_MPIO_COLLECTIVE);
  double dummy = 0;
  return H5Dread(set.id, mem_type, mspace.id, fspace.id, xfer.id, count == 0 ? &dummy : out) >= 0;
}

struct SetInfo {
  std::string name;
  std::vector<hsize_t> dims;
};

std::vector<SetInfo> datasets(hid_t group) {
  std::vector<SetInfo> out;
  auto visit = [](hid_t loc, const char* name, const H5L_info_t*, void* data) -> herr_t {
    Id set(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
    if (set.id < 0) return 0;
    Id space(H5Dget_space(set.id), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.id);
    if (rank < 1 || rank > 2) return 0;
    SetInfo d{name, std::vector<hsize_t>(static_cast<std::size_t>(rank))};
    H5Sget_simple_extent_dims(space.id, d.dims.data(), nullptr);
    static_cast<std::vector<SetInfo>*>(data)->push_back(std::move(d));
    return 0;
  };
  hsize_t idx = 0;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &out);
  return out;
}

std::optional<std::string> metadata(io::Snapshot& s, const std::map<std::string, Attr>& attrs) {
  auto one = [&](const char* name) -> const Attr* {
    const auto it = attrs.find(name);
    return it == attrs.end() || it->second.reals.size() != 1 ? nullptr : &it->second;
  };
  const Attr *time = one("time"), *step = one("step"), *index = one("__output_index"),
             *dim = one("__dim");
  if (!time || !step || !index || !dim) return "attributes time, step, __output_index or __dim";
  s.time = time->reals[0];
  s.step = static_cast<std::int64_t>(step->reals[0]);
  s.output_index = static_cast<std::int64_t>(index->reals[0]);
  s.dim = static_cast<int>(dim->reals[0]);
  for (const auto& [name, a] : attrs) {
    if (a.text || a.reals.empty() || a.reals.size() > 9 || name == "time" || name == "step" ||
        name == "__output_index" || name == "__dim" || name == "__complete")
      continue;
    io::Global g;
    const bool state = name.starts_with("__");
    g.name = state ? name.substr(2) : name;
    g.components = static_cast<int>(a.reals.size());
    std::copy(a.reals.begin(), a.reals.end(), g.value.begin());
    (state ? s.state : s.globals).push_back(std::move(g));
  }
  return std::nullopt;
}

std::optional<std::string> read_share(const Comm& c, hid_t group, io::Snapshot& s) {
  if (auto e = metadata(s, attributes(group))) return "missing " + *e;
  if (s.dim < 1 || s.dim > 3) return fmt::format("dimension {} in '__dim'", s.dim);
  const auto sets = datasets(group);
  const auto r = std::find_if(sets.begin(), sets.end(), [](auto& d) { return d.name == "r"; });
  if (r == sets.end() || r->dims.size() != 2 || r->dims[1] != 3)
    return std::string("dataset 'r' missing or not N x 3");
  const hsize_t total = r->dims[0];
  const hsize_t first = total * static_cast<hsize_t>(c.rank) / static_cast<hsize_t>(c.size);
  const hsize_t last = total * static_cast<hsize_t>(c.rank + 1) / static_cast<hsize_t>(c.size);
  const hsize_t n = last - first;
  const auto dim = static_cast<std::size_t>(s.dim);
  s.n = static_cast<std::size_t>(n);
  std::vector<double> padded(n * 9);
  if (!read_rows(group, "r", H5T_NATIVE_DOUBLE, first, n, 3, padded.data()))
    return std::string("cannot read 'r'");
  s.r.resize(n * dim);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t q = 0; q < dim; ++q) s.r[k * dim + q] = padded[3 * k + q];
  s.id.resize(n);
  s.gid.resize(n);
  if (!read_rows(group, "id", H5T_NATIVE_INT64, first, n, 1, s.id.data()) ||
      !read_rows(group, "gid", H5T_NATIVE_INT32, first, n, 1, s.gid.data()))
    return std::string("cannot read 'id' or 'gid'");
  for (const SetInfo& d : sets) {
    if (d.name == "r" || d.name == "id" || d.name == "gid" || d.dims[0] != total) continue;
    const hsize_t width = d.dims.size() == 2 ? d.dims[1] : 1;
    if (width != 1 && width != 3 && width != 9) return fmt::format("dataset '{}' shape", d.name);
    if (!read_rows(group, d.name, H5T_NATIVE_DOUBLE, first, n, width, padded.data()))
      return fmt::format("cannot read '{}'", d.name);
    io::Array a;
    a.name = d.name;
    a.components = static_cast<int>(width);
    a.dim_components = io::detail::dim_components_of(a.components, s.dim);
    a.data.resize(n * static_cast<std::size_t>(a.dim_components));
    for (std::size_t k = 0; k < n; ++k)
      io::detail::unpad_tuple(padded.data() + k * width, a.components, s.dim,
                              a.data.data() + k * static_cast<std::size_t>(a.dim_components));
    s.fields.push_back(std::move(a));
  }
  for (double v : s.r)
    if (!std::isfinite(v)) return std::string("non-finite value in 'r'");
  return std::nullopt;
}

}  // namespace

std::variant<io::Snapshot, io::Error> read_h5_share(const Comm& c, const std::string& spec) {
  std::string path = spec, group_name;
  const auto colon = spec.rfind(':');
  if (colon != std::string::npos && spec.find(".h5", colon) == std::string::npos) {
    path = spec.substr(0, colon);
    group_name = spec.substr(colon + 1);
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl.id, c.comm, MPI_INFO_NULL);
  Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id), H5Fclose);
  std::string err;
  io::Snapshot s;
  if (file.id < 0) {
    err = "not a readable HDF5 file";
  } else {
    if (group_name.empty()) group_name = last_complete(file.id);
    Id group(group_name.empty() ? -1 : H5Gopen2(file.id, group_name.c_str(), H5P_DEFAULT),
             H5Gclose);
    if (group.id < 0) {
      err = group_name.empty() ? "no complete output step" : "no output step '" + group_name + "'";
    } else if (!complete(attributes(group.id))) {
      err = group_name + ": incomplete output step";
    } else if (auto e = read_share(c, group.id, s)) {
      err = group_name + ": " + *e;
    }
  }
  if (first_failure(c, err.empty()) >= 0)
    return io::Error{
        fmt::format("{}: {}", path, err.empty() ? "read failed on another rank" : err)};
  return s;
}

}  // namespace nrt::mpi
