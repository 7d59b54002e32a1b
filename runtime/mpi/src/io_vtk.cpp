// nrt::mpi::VtkSeries and read_vtk_share: VTK output as one legacy piece per rank plus a .pvd
// collection, and the restart from a serial .vtk file or from the pieces of any rank count.
#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <type_traits>

#include "nrt/mpi/io.hpp"
#include "src/io_detail.hpp"

namespace nrt::mpi {
namespace {

std::optional<io::Error> agreed(const Comm& c, const std::optional<io::Error>& mine) {
  std::string e = agree_error(c, mine ? mine->message : std::string());
  if (e.empty()) return std::nullopt;
  return io::Error{std::move(e)};
}

/// The value of attribute `key` inside [at, close) of `text`, or npos.
std::size_t attribute(const std::string& text, const char* key, std::size_t at, std::size_t close) {
  const std::size_t k = text.find(key, at);
  return k == std::string::npos || k > close ? std::string::npos : k + std::strlen(key);
}

}  // namespace

std::string VtkSeries::piece_name(std::int64_t output_index, int rank) {
  return fmt::format("{}.p{:04d}.vtk", io::step_name(output_index), rank);
}

std::optional<io::Error> VtkSeries::open(const Comm& c, const std::string& dir,
                                         const std::string& name, bool binary, bool restart,
                                         std::int64_t first_index) {
  comm_ = c;
  dir_ = dir;
  name_ = name;
  binary_ = binary;
  entries_.clear();
  std::optional<io::Error> mine;
  if (c.root()) {
    mine = io::ensure_directory(dir);
    if (!mine && restart) load_pvd(first_index);
  }
  return agreed(c, mine);
}

/// Keeps the entries of an existing CASE.pvd whose file starts with step_NNNNNN, NNNNNN below
/// `first_index` (with their part numbers: the series may change its rank count on a restart).
void VtkSeries::load_pvd(std::int64_t first_index) {
  std::ifstream in(dir_ + "/" + name_ + ".pvd");
  if (!in) return;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t close = text.find("/>", at);
    const std::size_t ts = attribute(text, "timestep=\"", at, close);
    const std::size_t fs = attribute(text, "file=\"", at, close);
    const std::size_t ps = attribute(text, "part=\"", at, close);
    if (ts == std::string::npos || fs == std::string::npos) continue;
    Entry e;
    e.time = std::strtod(text.c_str() + ts, nullptr);
    e.part = ps == std::string::npos ? 0 : std::atoi(text.c_str() + ps);
    e.file = text.substr(fs, text.find('"', fs) - fs);
    if (e.file.size() < 11 || e.file.compare(0, 5, "step_") != 0) continue;
    e.index = std::strtoll(e.file.c_str() + 5, nullptr, 10);
    if (e.index < first_index) entries_.push_back(e);
  }
}

std::optional<io::Error> VtkSeries::append(const io::SnapshotView& local, std::string& file) {
  const std::int64_t index = local.output_index;
  const std::string mine = dir_ + "/" + piece_name(index, comm_.rank);
  if (auto e = agreed(comm_, io::write_vtk(mine, local, binary_))) return e;
  std::optional<io::Error> pvd;
  if (comm_.root()) {
    while (!entries_.empty() && entries_.back().index >= index) entries_.pop_back();
    for (int p = 0; p < comm_.size; ++p)
      entries_.push_back(Entry{local.time, p, piece_name(index, p), index});
    std::vector<io::PvdEntry> parts;
    parts.reserve(entries_.size());
    for (const Entry& e : entries_) parts.push_back(io::PvdEntry{e.time, e.part, e.file});
    pvd = io::write_pvd(dir_ + "/" + name_ + ".pvd", parts);
  }
  if (auto e = agreed(comm_, pvd)) return e;
  file = dir_ + "/" + io::step_name(index) + ".p*.vtk";
  return std::nullopt;
}

namespace {

/// Keeps particles [first, last) of a snapshot.
void keep_rows(io::Snapshot& s, std::size_t first, std::size_t last) {
  auto cut = [&](auto& v, std::size_t width) {
    using V = std::decay_t<decltype(v)>;
    v = V(v.begin() + static_cast<std::ptrdiff_t>(first * width),
          v.begin() + static_cast<std::ptrdiff_t>(last * width));
  };
  cut(s.r, static_cast<std::size_t>(s.dim));
  cut(s.id, 1);
  cut(s.gid, 1);
  for (io::Array& a : s.fields) cut(a.data, static_cast<std::size_t>(a.dim_components));
  s.n = last - first;
}

/// Appends the particles of `more` (same fields by name and shape): error message or "".
std::string append_rows(io::Snapshot& into, const io::Snapshot& more, const std::string& path) {
  if (more.dim != into.dim || more.fields.size() != into.fields.size())
    return fmt::format("{}: its pieces have different fields", path);
  into.r.insert(into.r.end(), more.r.begin(), more.r.end());
  into.id.insert(into.id.end(), more.id.begin(), more.id.end());
  into.gid.insert(into.gid.end(), more.gid.begin(), more.gid.end());
  for (io::Array& a : into.fields) {
    const io::Array* b = more.find_field(a.name);
    if (!b || b->dim_components != a.dim_components)
      return fmt::format("{}: its pieces have different fields ('{}')", path, a.name);
    a.data.insert(a.data.end(), b->data.begin(), b->data.end());
  }
  into.n += more.n;
  return {};
}

/// This rank's pieces of "BASE.vtk" (BASE.pRRRR.vtk, `pieces` of them) in one snapshot.
std::variant<io::Snapshot, io::Error> read_pieces(const Comm& c, const std::string& path,
                                                  int pieces) {
  const std::string base = path.substr(0, path.size() - 4);
  auto piece = [&](int p) { return fmt::format("{}.p{:04d}.vtk", base, p); };
  io::Snapshot mine;
  bool first = true;
  for (int p = c.rank < pieces ? c.rank : 0; p < pieces; p += c.size) {
    auto got = io::read_snapshot(piece(p));
    if (auto* e = std::get_if<io::Error>(&got)) return *e;
    auto& snap = std::get<io::Snapshot>(got);
    if (first) {
      mine = std::move(snap);
      first = false;
    } else if (std::string e = append_rows(mine, snap, path); !e.empty()) {
      return io::Error{e};
    }
    if (c.rank >= pieces) {  // more ranks than pieces: piece 0 for its metadata only
      keep_rows(mine, 0, 0);
      break;
    }
  }
  return mine;
}

}  // namespace

std::variant<io::Snapshot, io::Error> read_vtk_share(const Comm& c, const std::string& path) {
  int pieces = 0;      // 0: a serial file
  std::error_code ec;  // never throws: a path that cannot be checked is a missing one
  if (c.root() && !std::filesystem::exists(path, ec) && path.size() > 4 &&
      path.compare(path.size() - 4, 4, ".vtk") == 0) {
    const std::string base = path.substr(0, path.size() - 4);
    while (std::filesystem::exists(fmt::format("{}.p{:04d}.vtk", base, pieces), ec)) ++pieces;
  }
  MPI_Bcast(&pieces, 1, MPI_INT, 0, c.comm);
  std::variant<io::Snapshot, io::Error> got =
      pieces > 0 ? read_pieces(c, path, pieces) : io::read_snapshot(path);
  const io::Error* err = std::get_if<io::Error>(&got);
  if (auto e = agreed(c, err ? std::optional<io::Error>(*err) : std::nullopt)) return *e;
  if (pieces == 0) {
    auto& snap = std::get<io::Snapshot>(got);
    const std::size_t n = snap.n, p = static_cast<std::size_t>(c.size);
    const std::size_t k = static_cast<std::size_t>(c.rank);
    keep_rows(snap, n * k / p, n * (k + 1) / p);
  }
  return got;
}

}  // namespace nrt::mpi
