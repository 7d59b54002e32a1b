// HDF5 output series (CASE.h5 + CASE.xdmf) and the HDF5 snapshot reader, on the HDF5 1.10 C API.
//
// Layout of CASE.h5:
//   /vertices_<n>            int32 [n] = 0..n-1, the polyvertex connectivity shared by steps with n
//   /step_000000/            one group per output (step_name(output_index))
//       r  float64 [n,3]     positions, zero-padded to 3
//       id int64 [n], gid int32 [n]
//       <field> float64 [n] (scalar), [n,3] (vector, zero-padded), [n,9] (matrix, row-major 3x3)
//     attributes: time (float64), step, __output_index (int64), __dim (int32), __case (string),
//       every global (float64 [components]), every state entry as __<name>, and __complete = 1,
//       written last: a group without it is ignored by readers and by the .xdmf.
//
// Crash safety: the file is opened, appended to, closed and fsynced for every output, so between
// outputs it is complete on disk. A kill -9 *during* an append can leave a partial group (ignored,
// since it lacks __complete) or, in the worst case, damaged HDF5 metadata: HDF5 1.10 has no
// journal, and copying the whole file per output would be too slow. CASE.xdmf is written
// atomically after the .h5 is closed and lists only complete groups, so it never refers to data
// that is not on disk. Runs that must survive kills mid-write should use the VTK formats.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "h5_module.hpp"
#include "io_detail.hpp"

namespace nrt::io {
namespace {

using h5::H5;
using h5::Quiet;
using h5::untimed;

H5 open_file(const std::string& path, unsigned flags) {
  H5 fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  return H5(H5Fopen(path.c_str(), flags, fapl.get()), H5Fclose);
}

bool write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  H5 space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  H5 set(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                    untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT),
         H5Dclose);
  static const double dummy = 0;
  return set && H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                         rows == 0 ? &dummy : data) >= 0;
}

bool write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                     const void* data, hsize_t count) {
  H5 space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  H5 attr(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
  return attr && H5Awrite(attr.get(), mem_type, data) >= 0;
}

bool write_string_attribute(hid_t loc, const std::string& name, std::string_view text) {
  H5 type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(1, text.size()));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5 space(H5Screate(H5S_SCALAR), H5Sclose);
  H5 attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
  std::string padded(text);
  padded.resize(std::max<std::size_t>(1, text.size()), '\0');
  return attr && H5Awrite(attr.get(), type.get(), padded.data()) >= 0;
}

/// Output-step groups of the file, by output index.
std::map<std::int64_t, std::string> step_groups(hid_t file) {
  std::map<std::int64_t, std::string> groups;
  auto visit = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    const std::string_view s(name);
    if (s.size() > 5 && s.starts_with("step_") &&
        s.find_first_not_of("0123456789", 5) == std::string_view::npos && s.size() < 24) {
      (*static_cast<std::map<std::int64_t, std::string>*>(
          data))[std::stoll(std::string(s.substr(5)))] = std::string(s);
    }
    return 0;
  };
  hsize_t idx = 0;
  H5Literate(file, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, visit, &groups);
  return groups;
}

bool write_step_arrays(hid_t group, const SnapshotView& s) {
  const std::size_t n = s.n;
  std::vector<double> padded(n * 9);
  const auto dim = static_cast<std::size_t>(s.dim);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < 3; ++c) padded[3 * k + c] = c < dim ? s.r[k * dim + c] : 0.0;
  bool ok = write_dataset(group, "r", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, padded.data(), n, 3) &&
            write_dataset(group, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, s.id, n, 0) &&
            write_dataset(group, "gid", H5T_STD_I32LE, H5T_NATIVE_INT32, s.gid, n, 0);
  for (const ArrayView& a : s.fields) {
    if (!ok) break;
    const auto width = static_cast<std::size_t>(a.components);
    for (std::size_t k = 0; k < n; ++k)
      detail::pad_tuple(a.data + k * static_cast<std::size_t>(a.dim_components), a.components,
                        s.dim, padded.data() + k * width);
    ok = write_dataset(group, std::string(a.name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, padded.data(),
                       n, width == 1 ? 0 : width);
  }
  return ok;
}

bool write_step_attributes(hid_t group, const SnapshotView& s) {
  const std::int32_t dim = s.dim, complete = 1;
  bool ok = write_attribute(group, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.time, 1) &&
            write_attribute(group, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &s.step, 1) &&
            write_attribute(group, "__output_index", H5T_STD_I64LE, H5T_NATIVE_INT64,
                            &s.output_index, 1) &&
            write_attribute(group, "__dim", H5T_STD_I32LE, H5T_NATIVE_INT32, &dim, 1) &&
            write_string_attribute(group, "__case", s.case_name);
  for (const Global& g : s.globals)
    ok = ok && write_attribute(group, g.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, g.value.data(),
                               static_cast<hsize_t>(g.components));
  for (const Global& g : s.state)
    ok = ok && write_attribute(group, "__" + g.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                               g.value.data(), static_cast<hsize_t>(g.components));
  return ok && write_attribute(group, "__complete", H5T_STD_I32LE, H5T_NATIVE_INT32, &complete, 1);
}

/// The shared connectivity 0..n-1 for n particles, created once.
bool ensure_vertices(hid_t file, std::size_t n) {
  const std::string name = fmt::format("vertices_{}", n);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) return true;
  std::vector<std::int32_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = static_cast<std::int32_t>(k);
  return write_dataset(file, name, H5T_STD_I32LE, H5T_NATIVE_INT32, ids.data(), n, 0);
}

std::string xdmf_path_of(const std::string& h5_path) {
  const auto dot = h5_path.rfind('.');
  const auto slash = h5_path.rfind('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? h5_path.substr(0, dot) : h5_path) + ".xdmf";
}

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

// ---- reading helpers, shared by the reader and the .xdmf writer -------------------------------

namespace {

struct AttrValue {
  bool is_string = false;
  std::string text;
  std::vector<double> reals;
  std::vector<std::int64_t> ints;
  bool integer = false;
};

/// All attributes of a group, by name.
std::map<std::string, AttrValue> read_attributes(hid_t group) {
  std::map<std::string, AttrValue> out;
  auto visit = [](hid_t loc, const char* name, const H5A_info_t*, void* data) -> herr_t {
    H5 attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    H5 type(H5Aget_type(attr.get()), H5Tclose);
    H5 space(H5Aget_space(attr.get()), H5Sclose);
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    if (!attr || !type || count < 0 || count > 64) return 0;
    AttrValue v;
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_STRING && H5Tis_variable_str(type.get()) <= 0) {
      const std::size_t size = H5Tget_size(type.get());
      std::string text(size * static_cast<std::size_t>(count), '\0');
      if (size > 4096 || H5Aread(attr.get(), type.get(), text.data()) < 0) return 0;
      v.is_string = true;
      v.text = text.substr(0, text.find('\0'));
    } else if (cls == H5T_INTEGER) {
      v.integer = true;
      v.ints.resize(static_cast<std::size_t>(count));
      if (H5Aread(attr.get(), H5T_NATIVE_INT64, v.ints.data()) < 0) return 0;
      for (std::int64_t i : v.ints) v.reals.push_back(static_cast<double>(i));
    } else if (cls == H5T_FLOAT) {
      v.reals.resize(static_cast<std::size_t>(count));
      if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, v.reals.data()) < 0) return 0;
    } else {
      return 0;
    }
    (*static_cast<std::map<std::string, AttrValue>*>(data))[name] = std::move(v);
    return 0;
  };
  hsize_t idx = 0;
  H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, visit, &out);
  return out;
}

struct DatasetInfo {
  std::string name;
  std::vector<hsize_t> dims;
  bool integer = false;
};

/// Datasets directly in a group, in name order.
std::vector<DatasetInfo> list_datasets(hid_t group) {
  std::vector<DatasetInfo> out;
  auto visit = [](hid_t loc, const char* name, const H5L_info_t* info, void* data) -> herr_t {
    if (info->type != H5L_TYPE_HARD) return 0;
    H5 set(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
    if (!set) return 0;
    H5 space(H5Dget_space(set.get()), H5Sclose);
    H5 type(H5Dget_type(set.get()), H5Tclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0 || rank > 4) return 0;
    DatasetInfo d{name, std::vector<hsize_t>(static_cast<std::size_t>(rank)),
                  H5Tget_class(type.get()) == H5T_INTEGER};
    H5Sget_simple_extent_dims(space.get(), d.dims.data(), nullptr);
    static_cast<std::vector<DatasetInfo>*>(data)->push_back(std::move(d));
    return 0;
  };
  hsize_t idx = 0;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &out);
  return out;
}

bool is_complete(const std::map<std::string, AttrValue>& attrs) {
  const auto it = attrs.find("__complete");
  return it != attrs.end() && it->second.integer && it->second.ints.size() == 1 &&
         it->second.ints[0] == 1;
}

void append_grid_attribute(std::string& xml, const std::string& name,
                           const std::vector<double>& v) {
  xml += fmt::format(
      "        <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
      "          <DataItem Dimensions=\"1 {}\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"XML\">",
      name, v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) xml += ' ';
    detail::append_double(xml, v[k]);
  }
  xml += "</DataItem>\n        </Attribute>\n";
}

void append_node_attribute(std::string& xml, const std::string& h5, const std::string& group,
                           const DatasetInfo& d) {
  const hsize_t width = d.dims.size() == 2 ? d.dims[1] : 1;
  const char* kind = width == 3 ? "Vector" : width == 9 ? "Tensor" : "Scalar";
  const std::string dims =
      width == 1 ? fmt::format("{}", d.dims[0]) : fmt::format("{} {}", d.dims[0], width);
  const int precision = d.integer ? (d.name == "gid" ? 4 : 8) : 8;
  xml += fmt::format(
      "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n"
      "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
      "Format=\"HDF\">{}:/{}/{}</DataItem>\n        </Attribute>\n",
      d.name, kind, dims, d.integer ? "Int" : "Float", precision, h5, group, d.name);
}

/// One <Grid> of the temporal collection for a complete group; empty if the group is unusable.
std::string grid_xml(hid_t file, const std::string& h5, const std::string& name) {
  H5 group(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group) return {};
  const auto attrs = read_attributes(group.get());
  if (!is_complete(attrs) || !attrs.contains("time")) return {};
  const auto sets = list_datasets(group.get());
  const auto r = std::find_if(sets.begin(), sets.end(), [](auto& d) { return d.name == "r"; });
  if (r == sets.end() || r->dims.size() != 2) return {};
  const hsize_t n = r->dims[0];
  std::string xml = fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", name);
  xml += "        <Time Value=\"";
  detail::append_double(xml, attrs.at("time").reals.at(0));
  xml += fmt::format(
      "\"/>\n        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{0}\" "
      "NodesPerElement=\"1\">\n          <DataItem Dimensions=\"{0}\" NumberType=\"Int\" "
      "Precision=\"4\" Format=\"HDF\">{1}:/vertices_{0}</DataItem>\n        </Topology>\n"
      "        <Geometry GeometryType=\"XYZ\">\n          <DataItem Dimensions=\"{0} 3\" "
      "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{1}:/{2}/r</DataItem>\n"
      "        </Geometry>\n",
      n, h5, name);
  for (const DatasetInfo& d : sets)
    if (d.name != "r" && !d.dims.empty() && d.dims[0] == n) append_node_attribute(xml, h5, name, d);
  for (const auto& [attr, value] : attrs)
    if (!attr.starts_with("__") && !value.is_string) append_grid_attribute(xml, attr, value.reals);
  return xml + "      </Grid>\n";
}

/// The .xdmf for the grids of a series (index -> <Grid> text, empty for unusable groups).
std::optional<Error> write_xdmf(const std::string& h5_path,
                                const std::map<std::int64_t, std::string>& grids) {
  std::string xml =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      "    <Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& [index, grid] : grids) xml += grid;
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return write_file_atomic(xdmf_path_of(h5_path), xml);
}

/// H5Series::open (io_hdf5_load.cpp): creates or keeps the file and writes the .xdmf of the
/// groups already there.
std::optional<Error> open_series(const std::string& h5_path, bool keep_existing,
                                 std::map<std::int64_t, std::string>& grids) {
  Quiet quiet;
  if (keep_existing && ::access(h5_path.c_str(), F_OK) == 0) {
    if (!open_file(h5_path, H5F_ACC_RDWR))
      return Error{
          fmt::format("cannot open '{}' for appending: not a writable HDF5 file", h5_path)};
  } else {
    const std::string tmp = fmt::format("{}.tmp.{}", h5_path, ::getpid());
    H5 file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    const bool created = file && file.reset() && detail::sync_file(tmp) == 0 &&
                         ::rename(tmp.c_str(), h5_path.c_str()) == 0;
    if (!created) {
      const int err = errno;
      ::unlink(tmp.c_str());
      return Error{fmt::format("cannot write '{}': {}", h5_path,
                               err ? detail::errno_text(err) : "HDF5 could not create it")};
    }
    detail::sync_parent_directory(h5_path);
  }
  grids.clear();
  if (H5 file = open_file(h5_path, H5F_ACC_RDONLY)) {
    for (const auto& [index, name] : step_groups(file.get()))
      grids[index] = grid_xml(file.get(), base_name(h5_path), name);
  }
  return write_xdmf(h5_path, grids);
}

/// H5Series::append: one output group, then the .xdmf rewritten.
std::optional<Error> append_series(const std::string& path, const SnapshotView& s,
                                   std::map<std::int64_t, std::string>& grids) {
  if (auto e = detail::check_snapshot(s, path)) return e;
  Quiet quiet;
  H5 file = open_file(path, H5F_ACC_RDWR);
  if (!file) return Error{fmt::format("cannot write '{}': not a writable HDF5 file", path)};
  const std::string name = step_name(s.output_index);
  for (auto it = grids.lower_bound(s.output_index); it != grids.end(); it = grids.erase(it))
    H5Ldelete(file.get(), step_name(it->first).c_str(), H5P_DEFAULT);
  if (H5Lexists(file.get(), name.c_str(), H5P_DEFAULT) > 0)
    H5Ldelete(file.get(), name.c_str(), H5P_DEFAULT);
  bool ok = ensure_vertices(file.get(), s.n);
  std::string grid;
  if (ok) {
    H5 group(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, untimed(H5P_GROUP_CREATE).get(),
                        H5P_DEFAULT),
             H5Gclose);
    ok = group && write_step_arrays(group.get(), s) && write_step_attributes(group.get(), s);
    group.reset();
    if (ok) grid = grid_xml(file.get(), base_name(path), name);
    if (!ok) H5Ldelete(file.get(), name.c_str(), H5P_DEFAULT);
  }
  ok = H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0 && file.reset() && ok;
  if (!ok)
    return Error{fmt::format("cannot write '{}': HDF5 failed writing group '{}'", path, name)};
  if (const int err = detail::sync_file(path))
    return Error{fmt::format("cannot write '{}': {}", path, detail::errno_text(err))};
  grids[s.output_index] = std::move(grid);
  return write_xdmf(path, grids);
}

}  // namespace

// ---- the reader ---------------------------------------------------------------------------------

namespace {

/// Whether a dataset of `count` elements fits in the file that holds it: our writer stores every
/// dataset contiguous and unfiltered, so a declared extent larger than the file is a corrupted
/// one, refused before anything is allocated for it (a fuzzed file declared 2^31 integers).
bool fits_in_file(hid_t set, hssize_t count) {
  H5 file(H5Iget_file_id(set), H5Fclose);
  H5 type(H5Dget_type(set), H5Tclose);
  hsize_t file_bytes = 0;
  if (!file || !type || H5Fget_filesize(file.get(), &file_bytes) < 0) return false;
  const std::size_t element = H5Tget_size(type.get());
  return element > 0 && static_cast<hsize_t>(count) <= file_bytes / element;
}

/// Reads a whole dataset as `mem_type` into `out` (resized to its element count).
template <class T>
bool read_dataset(hid_t group, const std::string& name, hid_t mem_type, std::vector<T>& out) {
  H5 set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set) return false;
  H5 space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0 || !fits_in_file(set.get(), count)) return false;
  out.resize(static_cast<std::size_t>(count));
  return count == 0 || H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
}

class H5Reader {
 public:
  H5Reader(hid_t group, std::string where) : group_(group), where_(std::move(where)) {}
  std::optional<Error> run(Snapshot& s);

 private:
  Error fail(const std::string& message) const { return Error{where_ + ": " + message}; }
  std::optional<Error> metadata(Snapshot& s, const std::map<std::string, AttrValue>& attrs);
  std::optional<Error> field(Snapshot& s, const DatasetInfo& d);
  std::optional<Error> finite(const std::vector<double>& v, const std::string& name) const {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]))
        return fail(fmt::format("non-finite value in '{}' at index {}", name, k));
    return std::nullopt;
  }
  hid_t group_;
  std::string where_;
};

std::optional<Error> H5Reader::metadata(Snapshot& s,
                                        const std::map<std::string, AttrValue>& attrs) {
  auto integer = [&](const char* name, std::int64_t& out) -> std::optional<Error> {
    const auto it = attrs.find(name);
    if (it == attrs.end() || !it->second.integer || it->second.ints.size() != 1)
      return fail(fmt::format("attribute '{}' missing or not one integer", name));
    out = it->second.ints[0];
    return std::nullopt;
  };
  std::int64_t dim = 0;
  if (auto e = integer("step", s.step)) return e;
  if (auto e = integer("__output_index", s.output_index)) return e;
  if (auto e = integer("__dim", dim)) return e;
  if (dim < 1 || dim > 3) return fail(fmt::format("dimension {} in '__dim'", dim));
  s.dim = static_cast<int>(dim);
  for (const auto& [name, value] : attrs) {
    if (name == "step" || name == "__output_index" || name == "__dim" || name == "__complete")
      continue;
    if (name == "__case") {
      s.case_name = value.text;
      continue;
    }
    if (value.is_string || value.reals.empty() || value.reals.size() > 9) continue;
    if (auto e = finite(value.reals, name)) return e;
    if (name == "time") {
      if (value.reals.size() != 1) return fail("attribute 'time' is not one number");
      s.time = value.reals[0];
      continue;
    }
    Global g;
    const bool state = name.starts_with("__");
    g.name = state ? name.substr(2) : name;
    g.components = static_cast<int>(value.reals.size());
    std::copy(value.reals.begin(), value.reals.end(), g.value.begin());
    (state ? s.state : s.globals).push_back(std::move(g));
  }
  if (!attrs.contains("time")) return fail("attribute 'time' is missing");
  return std::nullopt;
}

std::optional<Error> H5Reader::field(Snapshot& s, const DatasetInfo& d) {
  const hsize_t width = d.dims.size() == 2 ? d.dims[1] : d.dims.size() == 1 ? 1 : 0;
  if (d.dims.empty() || d.dims[0] != s.n || (width != 1 && width != 3 && width != 9))
    return fail(fmt::format("dataset '{}' has shape {}, expected {}, {}x3 or {}x9", d.name,
                            fmt::join(d.dims, "x"), s.n, s.n, s.n));
  std::vector<double> raw;
  if (!read_dataset(group_, d.name, H5T_NATIVE_DOUBLE, raw))
    return fail(fmt::format("cannot read dataset '{}'", d.name));
  if (auto e = finite(raw, d.name)) return e;
  Array a;
  a.name = d.name;
  a.components = static_cast<int>(width);
  a.dim_components = detail::dim_components_of(a.components, s.dim);
  a.data.resize(s.n * static_cast<std::size_t>(a.dim_components));
  for (std::size_t k = 0; k < s.n; ++k)
    detail::unpad_tuple(raw.data() + k * width, a.components, s.dim,
                        a.data.data() + k * static_cast<std::size_t>(a.dim_components));
  s.fields.push_back(std::move(a));
  return std::nullopt;
}

std::optional<Error> H5Reader::run(Snapshot& s) {
  if (auto e = metadata(s, read_attributes(group_))) return e;
  const auto sets = list_datasets(group_);
  const auto r = std::find_if(sets.begin(), sets.end(), [](auto& d) { return d.name == "r"; });
  if (r == sets.end() || r->dims.size() != 2 || r->dims[1] != 3)
    return fail("dataset 'r' missing or not n x 3");
  s.n = static_cast<std::size_t>(r->dims[0]);
  std::vector<double> padded;
  if (!read_dataset(group_, "r", H5T_NATIVE_DOUBLE, padded)) return fail("cannot read 'r'");
  if (auto e = finite(padded, "r")) return e;
  const auto dim = static_cast<std::size_t>(s.dim);
  s.r.resize(s.n * dim);
  for (std::size_t k = 0; k < s.n; ++k)
    for (std::size_t c = 0; c < dim; ++c) s.r[k * dim + c] = padded[3 * k + c];
  if (!read_dataset(group_, "id", H5T_NATIVE_INT64, s.id) || s.id.size() != s.n)
    return fail(fmt::format("dataset 'id' missing or not {} integers", s.n));
  if (!read_dataset(group_, "gid", H5T_NATIVE_INT32, s.gid) || s.gid.size() != s.n)
    return fail(fmt::format("dataset 'gid' missing or not {} integers", s.n));
  for (const DatasetInfo& d : sets)
    if (d.name != "r" && d.name != "id" && d.name != "gid")
      if (auto e = field(s, d)) return e;
  return std::nullopt;
}

}  // namespace

namespace {

/// The .h5 reader (detail::read_h5 forwards here).
std::variant<Snapshot, Error> read_h5_group(const std::string& path,
                                            const std::string& group_name) {
  Quiet quiet;
  if (auto e = detail::check_readable(path)) return *e;
  H5 file = open_file(path, H5F_ACC_RDONLY);
  if (!file) return Error{fmt::format("{}: not an HDF5 file", path)};
  std::string name = group_name;
  if (name.empty()) {
    const auto groups = step_groups(file.get());
    for (auto it = groups.rbegin(); it != groups.rend() && name.empty(); ++it) {
      H5 group(H5Gopen2(file.get(), it->second.c_str(), H5P_DEFAULT), H5Gclose);
      if (group && is_complete(read_attributes(group.get()))) name = it->second;
    }
    if (name.empty()) return Error{fmt::format("{}: no complete output step", path)};
  }
  if (H5Lexists(file.get(), name.c_str(), H5P_DEFAULT) <= 0)
    return Error{fmt::format("{}: no output step '{}'", path, detail::printable(name))};
  H5 group(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group) return Error{fmt::format("{}: '{}' is not a group", path, detail::printable(name))};
  if (!is_complete(read_attributes(group.get())))
    return Error{
        fmt::format("{}:{}: incomplete output step (the run was interrupted while "
                    "writing it)",
                    path, name)};
  Snapshot s;
  if (auto e = H5Reader(group.get(), path + ":" + name).run(s)) return *e;
  return s;
}

}  // namespace

}  // namespace nrt::io

extern "C" __attribute__((visibility("default"))) const nrt::io::detail::H5Module*
nrt_hdf5_module() {
  static const nrt::io::detail::H5Module table{nrt::io::detail::kH5ModuleVersion,
                                               nrt::io::open_series, nrt::io::append_series,
                                               nrt::io::read_h5_group};
  return &table;
}
