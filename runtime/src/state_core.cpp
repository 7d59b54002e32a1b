// nrt::StateCore<D>: confinement, cell-list rebuilds and particle sets (D = 1, 2, 3).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <variant>

#include <fmt/format.h>

#include "nrt/io.hpp"
#include "nrt/parallel.hpp"
#include "nrt/state.hpp"

namespace nrt {

namespace {
/// Bytes of memory this process may use: the physical memory, or the address-space limit
/// (`ulimit -v`) when that is lower (0 when neither is known).
double available_memory() {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  double bytes = pages * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double as = static_cast<double>(limit.rlim_cur);
    bytes = bytes > 0 ? std::min(bytes, as) : as;
  }
  return bytes > 0 ? bytes : 0.0;
}

/// What is wrong with a domain whose entries come from params (`--set`), or "" (nautc checks
/// constant ones): every entry finite, cell > 0, max - min >= cell along each axis, and a dense
/// cell list (9 bytes a cell, padding layers included, indexed by int) that fits in half the
/// memory available here.
template <int D>
std::string domain_error(const Domain<D>& dom) {
  double cells = 1;
  for (int a = 0; a < D; ++a) {
    const double lo = dom.min[a], hi = dom.max[a], c = dom.cell[a];
    const std::string axis = D > 1 ? fmt::format(" along {}", "xyz"[a]) : "";
    if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(c))
      return fmt::format(
          "the domain's min, max and cell{} must be finite (min {}, max {}, cell {})", axis, lo, hi,
          c);
    if (!(c > 0)) return fmt::format("the cell size must be positive{}, not {}", axis, c);
    if (!(hi > lo))
      return fmt::format("the domain's max must be above its min{} ({} <= {})", axis, hi, lo);
    if (hi - lo < c)
      return fmt::format("the domain is smaller than one cell{} ({} < {})", axis, hi - lo, c);
    cells *= std::floor((hi - lo) / c + 1e-9) + 2.0;
  }
  if (cells > 2147483647.0)
    return fmt::format(
        "the domain has {:.3g} cells, more than the cell list can index (2.1e9): "
        "use a larger cell",
        cells);
  const double memory = available_memory(), gib = 1024.0 * 1024.0 * 1024.0;
  if (memory > 0 && cells * 9.0 > memory / 2)
    return fmt::format(
        "the domain's cell list of {:.3g} cells ({:.1f} GiB) does not fit in half "
        "of the {:.1f} GiB of memory available here: use a larger cell",
        cells, cells * 9.0 / gib, memory / gib);
  return "";
}
}  // namespace

template <int D>
void StateCore<D>::setup(const CaseInfo<D>& info) {
  info_ = info;
  if (const std::string e = domain_error(info.domain); !e.empty()) {
    setup_error(e);
    return;
  }
  if (n > 0 && !restored_inside(info.domain)) return;  // particles restored from a --restart file
  nb_.setup(info.domain);
  source_dir = info.source_dir;
  stale = true;
}

template <int D>
bool StateCore<D>::restored_inside(const Domain<D>& dom) {
  const Vec<D>* r = positions();
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < D; ++a) {
      if (r[i][a] >= dom.min[a] && r[i][a] <= dom.max[a]) continue;
      std::string at;
      for (int b = 0; b < D; ++b) at += fmt::format("{}{}", b ? ", " : "", r[i][b]);
      setup_error(
          fmt::format("--restart: particle id {} at ({}) lies outside the domain, [{}, {}] "
                      "in {}: the file was written with another domain (a param set "
                      "differently?)",
                      ids()[i], at, dom.min[a], dom.max[a], "xyz"[a]));
      return false;
    }
  return true;
}

template <int D>
void StateCore<D>::moved() {
  const double t0 = profiling ? wall_seconds() : 0.0;
  const Domain<D>& dom = info_.domain;
  keep_.resize(n);
  Vec<D>* r = positions();
  std::uint8_t* keep = keep_.data();
  const int count = n;
  const unsigned lost = parallel_or(count > 4096, [&](unsigned& any) {
#pragma omp for schedule(static) nowait
    for (int i = 0; i < count; ++i) {
      const bool gone = confine(dom, r[i]) == Confined::removed;
      keep[i] = gone ? 0 : 1;
      any |= gone ? 1u : 0u;
    }
  });
  if (lost != 0u) {
    int kept = 0;
    for (int i = 0; i < count; ++i) kept += keep[i];
    resize_arrays(n);
    compact_arrays(keep, kept);
  }
  stale = true;
  if (profiling) profile.moved += wall_seconds() - t0;
}

template <int D>
void StateCore<D>::rebuild() {
  const double t0 = profiling ? wall_seconds() : 0.0;
  const bool permuted = nb_.sort(positions(), n);  // arrays hold >= n entries here
  const double t1 = profiling ? wall_seconds() : 0.0;
  if (permuted) permute_arrays(nb_.perm(), nb_.perm_begin(), nb_.perm_end());
  const double t2 = profiling ? wall_seconds() : 0.0;
  const int ng = nb_.build_ghosts(positions(), n);
  resize_arrays(static_cast<std::size_t>(n) + ng);  // no-op when the ghost count is unchanged
  nb_.ghost_positions(positions());
  if (nb_.ghosts_changed()) {
    nb_.refresh(static_cast<std::int64_t*>(arrays[1].data(arrays[1].vec)), false);
    nb_.refresh(static_cast<std::int32_t*>(arrays[2].data(arrays[2].vec)), false);
  }
  stale = false;
  if (profiling) {
    const double t3 = wall_seconds();
    profile.sort += t1 - t0;
    profile.permute += t2 - t1;
    profile.ghosts += t3 - t2;
    profile.rebuild += t3 - t0;
    ++profile.rebuilds;
  }
}

namespace {

/// The first of `count` points that lies outside the box on an axis that does not wrap
/// (cut-off: [min, max); symmetric: [min, max]), or -1; `axis` is set to its axis.
template <int D>
int first_outside(const Domain<D>& dom, const double* xyz, int count, int& axis) {
  for (int k = 0; k < count; ++k)
    for (int a = 0; a < D; ++a) {
      const double v = xyz[static_cast<std::size_t>(k) * D + a];
      const bool wraps = dom.boundary[a] == Boundary::periodic;
      const bool open_top = dom.boundary[a] == Boundary::cutoff;
      if (!(v == v) ||
          (!wraps && (v < dom.min[a] || v > dom.max[a] || (open_top && v == dom.max[a])))) {
        axis = a;
        return k;
      }
    }
  return -1;
}

}  // namespace

template <int D>
Range StateCore<D>::append_positions(const double* xyz, int count, std::int32_t group) {
  int axis = 0;
  if (const int k = first_outside(info_.domain, xyz, count, axis); k >= 0) {
    std::string at;
    for (int a = 0; a < D; ++a)
      at += fmt::format("{}{}", a ? ", " : "", xyz[static_cast<std::size_t>(k) * D + a]);
    const char* names = "xyz";
    setup_error(fmt::format(
        "particle {} of the set with gid {} starts outside the domain: ({}) is not within "
        "[{}, {}] in {}, which does not wrap (a {} boundary)",
        k + 1, group, at, info_.domain.min[axis], info_.domain.max[axis], names[axis],
        info_.domain.boundary[axis] == Boundary::cutoff ? "cutoff" : "symmetric"));
    return Range{n, n, {}};
  }
  resize_arrays(n);
  Range rg;
  rg.begin = n;
  rg.end = n + count;
  resize_arrays(static_cast<std::size_t>(n) + count);
  Vec<D>* r = positions();
  auto* id = static_cast<std::int64_t*>(arrays[1].data(arrays[1].vec));
  auto* gid = static_cast<std::int32_t*>(arrays[2].data(arrays[2].vec));
  for (int k = 0; k < count; ++k) {
    for (int a = 0; a < D; ++a) r[n + k][a] = xyz[static_cast<std::size_t>(k) * D + a];
    id[n + k] = next_id++;
    gid[n + k] = group;
  }
  n += count;
  stale = true;
  return rg;
}

template <int D>
Range StateCore<D>::add_lattice(const Vec<D>& origin, const Vec<D>& size, const Vec<D>& spacing,
                                std::int32_t group) {
  long long count[D];
  long long total = 1;
  for (int a = 0; a < D; ++a) {
    const double k = spacing[a] > 0.0 ? std::floor(size[a] / spacing[a] + 1e-9) : 0.0;
    count[a] = k > 0.0 && k < 2e9 ? static_cast<long long>(k) : 0;
    total *= count[a];
    if (total > 2000000000LL) break;
  }
  if (total > 2000000000LL) {
    setup_error("a lattice particle set has more than 2e9 particles");
    return Range{n, n, {}};
  }
  for (int a = 0; a < D; ++a)
    if (!(size[a] >= 0.0) || !(spacing[a] > 0.0)) {
      setup_error(
          fmt::format("a lattice (gid {}) has size {} and spacing {} in {}: the size must "
                      "be >= 0 and the spacing > 0",
                      group, size[a], spacing[a], "xyz"[a]));
      return Range{n, n, {}};
    }
  // Positions alone take D doubles a particle; every field and the cell list take more. Refuse
  // a set whose positions would not fit in half the machine's memory (rather than bad_alloc).
  const double memory = available_memory();
  if (memory > 0 && static_cast<double>(total) * D * 8.0 * 4.0 > memory) {
    setup_error(
        fmt::format("a lattice (gid {}) of {} particles does not fit in the {:.1f} GiB "
                    "of memory available here",
                    group, total, memory / (1024.0 * 1024.0 * 1024.0)));
    return Range{n, n, {}};
  }
  std::vector<double> xyz(static_cast<std::size_t>(total) * D);
  for (long long q = 0; q < total; ++q) {
    long long rest = q;
    for (int a = 0; a < D; ++a) {
      const long long k = rest % count[a];
      rest /= count[a];
      xyz[static_cast<std::size_t>(q) * D + a] =
          origin[a] + spacing[a] * (static_cast<double>(k) + 0.5);
    }
  }
  return append_positions(xyz.data(), static_cast<int>(total), group);
}

template <int D>
Range StateCore<D>::add_points(const char* path, std::int32_t group) {
  const std::string full = resolve(path);
  auto got = io::read_points(full, D);
  if (auto* e = std::get_if<io::Error>(&got)) {
    setup_error(e->message);
    return Range{n, n, {}};
  }
  const io::Points& pts = std::get<io::Points>(got);
  return append_positions(pts.xyz.data(), static_cast<int>(pts.n), group);
}

template <int D>
Range StateCore<D>::add_snapshot(const char* path, std::int32_t group) {
  const std::string full = resolve(path);
  auto got = io::read_snapshot(full);
  if (auto* e = std::get_if<io::Error>(&got)) {
    setup_error(e->message);
    return Range{n, n, {}};
  }
  const io::Snapshot& snap = std::get<io::Snapshot>(got);
  if (snap.dim != D) {
    setup_error(fmt::format("{}: a {}-D snapshot in a {}-D case", full, snap.dim, D));
    return Range{n, n, {}};
  }
  Range rg = append_positions(snap.r.data(), static_cast<int>(snap.n), group);
  auto* gid = static_cast<std::int32_t*>(arrays[2].data(arrays[2].vec));
  if (group < 0)
    for (int k = rg.begin; k < rg.end; ++k) gid[k] = snap.gid[k - rg.begin];
  for (std::size_t k = 3; k < arrays.size(); ++k) {
    const ArrayRef& a = arrays[k];
    const io::Array* src = snap.find_field(a.name);
    if (!src) continue;
    if (src->dim_components != a.doubles) {
      setup_error(fmt::format("{}: field '{}' has {} components per particle, the case expects {}",
                              full, a.name, src->dim_components, a.doubles));
      continue;
    }
    auto* dst = static_cast<unsigned char*>(a.data(a.vec)) +
                static_cast<std::size_t>(rg.begin) * a.elem_size;
    std::memcpy(dst, src->data.data(), snap.n * a.elem_size);
    rg.from_file.push_back(a.name);
  }
  return rg;
}

template class StateCore<1>;
template class StateCore<2>;
template class StateCore<3>;

}  // namespace nrt
