// nrt::mpi::H5Series and read_h5_share: collective parallel-HDF5 output and restart input in the
// serial writer's layout (runtime/src/io_hdf5.cpp describes it).
#include <hdf5.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "nrt/mpi/io.hpp"
#include "src/h5_handle.hpp"
#include "src/io_detail.hpp"

namespace nrt::mpi {
namespace {

using io::h5::H5;
using io::h5::Quiet;
using io::h5::untimed;

H5 file_access(const Comm& c) {
  H5 fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl.get(), c.comm, MPI_INFO_NULL);
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  return fapl;
}

/// The same error on every rank: the lowest failing rank's message.
std::optional<io::Error> agree(const Comm& c, std::optional<io::Error> mine) {
  const int bad = first_failure(c, !mine);
  if (bad < 0) return std::nullopt;
  std::int64_t len = bad == c.rank ? static_cast<std::int64_t>(mine->message.size()) : 0;
  MPI_Bcast(&len, 1, MPI_INT64_T, bad, c.comm);
  std::string text(static_cast<std::size_t>(len), '\0');
  if (bad == c.rank) text = mine->message;
  MPI_Bcast(text.data(), static_cast<int>(std::min<std::int64_t>(len, 1 << 30)), MPI_CHAR, bad,
            c.comm);
  return io::Error{fmt::format("rank {}: {}", bad, text)};
}

/// Collective write of rows [offset, offset + n) of a [total, cols] dataset (cols 0: 1-D).
bool write_rows(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                const void* data, hsize_t n, hsize_t offset, hsize_t total, hsize_t cols) {
  const int rank = cols == 0 ? 1 : 2;
  const hsize_t dims[2] = {total, cols}, count[2] = {n, cols}, start[2] = {offset, 0};
  H5 fspace(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  H5 set(H5Dcreate2(loc, name.c_str(), file_type, fspace.get(), H5P_DEFAULT,
                    untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT),
         H5Dclose);
  if (!set) return false;
  if (total == 0) return true;  // a collective write of nothing fails (mpi.md, pitfall 1)
  H5 mspace(H5Screate_simple(rank, count, nullptr), H5Sclose);
  if (n == 0) {
    H5Sselect_none(fspace.get());
    H5Sselect_none(mspace.get());
  } else {
    H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  }
  H5 xfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(xfer.get(), H5FD_MPIO_COLLECTIVE);
  static const double dummy = 0;
  return H5Dwrite(set.get(), mem_type, mspace.get(), fspace.get(), xfer.get(),
                  n == 0 ? &dummy : data) >= 0;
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

struct Rows {
  hsize_t n, offset, total;
};

bool write_arrays(hid_t group, const io::SnapshotView& s, Rows rows) {
  const std::size_t n = s.n, dim = static_cast<std::size_t>(s.dim);
  std::vector<double> padded(n * 9);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < 3; ++c) padded[3 * k + c] = c < dim ? s.r[k * dim + c] : 0.0;
  bool ok = write_rows(group, "r", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, padded.data(), rows.n,
                       rows.offset, rows.total, 3) &&
            write_rows(group, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, s.id, rows.n, rows.offset,
                       rows.total, 0) &&
            write_rows(group, "gid", H5T_STD_I32LE, H5T_NATIVE_INT32, s.gid, rows.n, rows.offset,
                       rows.total, 0);
  for (const io::ArrayView& a : s.fields) {
    if (!ok) break;
    const auto width = static_cast<std::size_t>(a.components);
    for (std::size_t k = 0; k < n; ++k)
      io::detail::pad_tuple(a.data + k * static_cast<std::size_t>(a.dim_components), a.components,
                            s.dim, padded.data() + k * width);
    ok = write_rows(group, std::string(a.name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, padded.data(),
                    rows.n, rows.offset, rows.total, width == 1 ? 0 : width);
  }
  return ok;
}

bool write_attributes(hid_t group, const io::SnapshotView& s) {
  const std::int32_t dim = s.dim, complete = 1;
  bool ok = write_attribute(group, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.time, 1) &&
            write_attribute(group, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &s.step, 1) &&
            write_attribute(group, "__output_index", H5T_STD_I64LE, H5T_NATIVE_INT64,
                            &s.output_index, 1) &&
            write_attribute(group, "__dim", H5T_STD_I32LE, H5T_NATIVE_INT32, &dim, 1) &&
            write_string_attribute(group, "__case", s.case_name);
  for (const io::Global& g : s.globals)
    ok = ok && write_attribute(group, g.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, g.value.data(),
                               static_cast<hsize_t>(g.components));
  for (const io::Global& g : s.state)
    ok = ok && write_attribute(group, "__" + g.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                               g.value.data(), static_cast<hsize_t>(g.components));
  return ok && write_attribute(group, "__complete", H5T_STD_I32LE, H5T_NATIVE_INT32, &complete, 1);
}

/// Collective: /vertices_N = 0..N-1 (int32, the serial writer's connectivity), once per N.
bool ensure_vertices(hid_t file, Rows rows) {
  const std::string name = fmt::format("vertices_{}", rows.total);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) return true;
  std::vector<std::int32_t> ids(rows.n);
  for (hsize_t k = 0; k < rows.n; ++k) ids[k] = static_cast<std::int32_t>(rows.offset + k);
  return write_rows(file, name, H5T_STD_I32LE, H5T_NATIVE_INT32, ids.data(), rows.n, rows.offset,
                    rows.total, 0);
}

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string xdmf_path_of(const std::string& h5) {
  const auto dot = h5.rfind('.'), slash = h5.rfind('/');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (ext ? h5.substr(0, dot) : h5) + ".xdmf";
}

/// The serial writer's <Grid> for one written group (datasets and attributes in name order).
std::string grid_xml(const std::string& h5, const std::string& name, const io::SnapshotView& s,
                     std::uint64_t total) {
  std::string xml = fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", name);
  xml += "        <Time Value=\"";
  io::detail::append_double(xml, s.time);
  xml += fmt::format(
      "\"/>\n        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{0}\" "
      "NodesPerElement=\"1\">\n          <DataItem Dimensions=\"{0}\" NumberType=\"Int\" "
      "Precision=\"4\" Format=\"HDF\">{1}:/vertices_{0}</DataItem>\n        </Topology>\n"
      "        <Geometry GeometryType=\"XYZ\">\n          <DataItem Dimensions=\"{0} 3\" "
      "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{1}:/{2}/r</DataItem>\n"
      "        </Geometry>\n",
      total, h5, name);
  struct Set {
    std::string name;
    int width;
    bool integer;
  };
  std::vector<Set> sets{{"gid", 1, true}, {"id", 1, true}};
  for (const io::ArrayView& a : s.fields)
    sets.push_back({std::string(a.name), a.components, false});
  std::sort(sets.begin(), sets.end(), [](const Set& a, const Set& b) { return a.name < b.name; });
  for (const Set& d : sets) {
    const char* kind = d.width == 3 ? "Vector" : d.width == 9 ? "Tensor" : "Scalar";
    const std::string dims =
        d.width == 1 ? fmt::format("{}", total) : fmt::format("{} {}", total, d.width);
    xml += fmt::format(
        "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n"
        "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
        "Format=\"HDF\">{}:/{}/{}</DataItem>\n        </Attribute>\n",
        d.name, kind, dims, d.integer ? "Int" : "Float", d.name == "gid" ? 4 : 8, h5, name, d.name);
  }
  std::map<std::string, std::vector<double>> attrs;
  attrs["time"] = {s.time};
  attrs["step"] = {static_cast<double>(s.step)};
  for (const io::Global& g : s.globals)
    attrs[g.name] = std::vector<double>(g.value.begin(), g.value.begin() + g.components);
  for (const auto& [attr, v] : attrs) {
    xml += fmt::format(
        "        <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
        "          <DataItem Dimensions=\"1 {}\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"XML\">",
        attr, v.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k > 0) xml += ' ';
      io::detail::append_double(xml, v[k]);
    }
    xml += "</DataItem>\n        </Attribute>\n";
  }
  return xml + "      </Grid>\n";
}

std::optional<io::Error> write_xdmf(const std::string& h5,
                                    const std::map<std::int64_t, std::string>& grids) {
  std::string xml =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      "    <Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& [index, grid] : grids) xml += grid;
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return io::write_file_atomic(xdmf_path_of(h5), xml);
}

/// Rank 0, restart: the <Grid>s of the complete groups already in `h5`. The serial series'
/// open (libnrt) scans the file and rewrites its .xdmf from them; the grids are read back from
/// that .xdmf.
std::optional<io::Error> existing_grids(const std::string& h5,
                                        std::map<std::int64_t, std::string>& grids) {
  io::H5Series serial;
  if (auto e = serial.open(h5, true)) return e;
  serial.close();
  std::ifstream in(xdmf_path_of(h5));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string open = "      <Grid Name=\"step_", close = "      </Grid>\n";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    const std::size_t end = text.find(close, at);
    if (end == std::string::npos) break;
    grids[std::strtoll(text.c_str() + at + open.size(), nullptr, 10)] =
        text.substr(at, end + close.size() - at);
    at = end;
  }
  return std::nullopt;
}

/// The output indices of rank 0's grids on every rank (H5Ldelete of old groups is collective).
void share_grid_keys(const Comm& c, std::map<std::int64_t, std::string>& grids) {
  std::int64_t count = static_cast<std::int64_t>(grids.size());
  MPI_Bcast(&count, 1, MPI_INT64_T, 0, c.comm);
  std::vector<std::int64_t> keys;
  for (const auto& [index, grid] : grids) keys.push_back(index);
  keys.resize(static_cast<std::size_t>(count));
  MPI_Bcast(keys.data(), static_cast<int>(count), MPI_INT64_T, 0, c.comm);
  for (std::int64_t k : keys) grids.emplace(k, std::string());
}

}  // namespace

std::optional<io::Error> H5Series::open(const Comm& c, const std::string& h5_path,
                                        bool keep_existing) {
  Quiet quiet;
  comm_ = c;
  path_.clear();
  grids_.clear();
  std::optional<io::Error> err;
  H5 fapl = file_access(c);
  int exists = 0;
  if (c.root()) exists = ::access(h5_path.c_str(), F_OK) == 0 ? 1 : 0;
  if (c.root() && keep_existing && exists) err = existing_grids(h5_path, grids_);
  if (auto e = agree(c, err)) return e;
  MPI_Bcast(&exists, 1, MPI_INT, 0, c.comm);
  if (keep_existing && exists) share_grid_keys(c, grids_);
  if (keep_existing && exists) {
    H5 file(H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
    if (!file) err = io::Error{fmt::format("cannot open '{}' for appending", h5_path)};
  } else {
    H5 file(H5Fcreate(h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!file || !file.reset()) err = io::Error{fmt::format("cannot write '{}'", h5_path)};
  }
  if (auto e = agree(c, err)) return e;
  if (c.root()) err = write_xdmf(h5_path, grids_);
  if (auto e = agree(c, err)) return e;
  path_ = h5_path;
  return std::nullopt;
}

std::optional<io::Error> H5Series::append(const io::SnapshotView& s) {
  if (path_.empty()) return io::Error{"cannot append to an HDF5 series that is not open"};
  Quiet quiet;
  std::optional<io::Error> err = io::detail::check_snapshot(s, path_);
  if (auto e = agree(comm_, err)) return e;
  const auto n = static_cast<std::int64_t>(s.n);
  const Rows rows{static_cast<hsize_t>(n), static_cast<hsize_t>(exscan_i64(comm_, n)),
                  static_cast<hsize_t>(sum_i64(comm_, n))};
  H5 fapl = file_access(comm_);
  H5 file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
  bool ok = static_cast<bool>(file);
  const std::string name = io::step_name(s.output_index);
  if (ok) {
    for (auto it = grids_.lower_bound(s.output_index); it != grids_.end(); it = grids_.erase(it))
      H5Ldelete(file.get(), io::step_name(it->first).c_str(), H5P_DEFAULT);
    if (H5Lexists(file.get(), name.c_str(), H5P_DEFAULT) > 0)
      H5Ldelete(file.get(), name.c_str(), H5P_DEFAULT);
    ok = ensure_vertices(file.get(), rows);
  }
  if (ok) {
    H5 group(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, untimed(H5P_GROUP_CREATE).get(),
                        H5P_DEFAULT),
             H5Gclose);
    ok = group && write_arrays(group.get(), s, rows) && write_attributes(group.get(), s);
  }
  ok = file && H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0 && file.reset() && ok;
  if (!ok) err = io::Error{fmt::format("cannot write '{}': HDF5 failed writing '{}'", path_, name)};
  if (auto e = agree(comm_, err)) return e;
  grids_[s.output_index] = grid_xml(base_name(path_), name, s, rows.total);
  if (comm_.root()) err = write_xdmf(path_, grids_);
  return agree(comm_, err);
}

}  // namespace nrt::mpi
