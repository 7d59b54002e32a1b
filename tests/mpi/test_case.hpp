#pragma once
// A small case shape shared by the MPI unit tests: r/id/gid plus a vector field v and an
// antisymmetric scalar w, each a known function of the id (so a test can check where every value
// came from), and helpers that place the same particles in a serial and in an MPI state.
#include <cmath>
#include <cstdint>

#include "nrt/mpi/state.hpp"

namespace mpitest {

template <int Dim>
struct TestCase {
  static constexpr int dim = Dim;
  using V = nrt::Vec<Dim>;
  struct Fields : nrt::Particles<Dim> {
    std::vector<V> v;
    std::vector<double> w;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
      f("w", w, nrt::FieldTraits{.antisymmetric = true});
    }
  };
  struct Globals {
    double dt = 0.001;
    template <class F>
    void visit(F&& f) {
      f("dt", dt, nrt::GlobalKind::var);
    }
  };
};

/// A deterministic pseudo-random number in [0, 1) from (id, salt).
inline double hash01(std::int64_t id, std::uint64_t salt) {
  std::uint64_t x =
      static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  x ^= x >> 31;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 29;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

template <int D>
nrt::Vec<D> v_of(std::int64_t id) {
  nrt::Vec<D> v{};
  for (int a = 0; a < D; ++a) v[a] = static_cast<double>(id) + 0.125 * (a + 1);
  return v;
}

/// A lattice over the box, jittered by up to `jitter` cells per axis, confined; fields set.
template <class S, int D>
void fill(S& s, const nrt::Domain<D>& dom, double spacing, double jitter) {
  nrt::Vec<D> size = dom.max - dom.min;
  s.add_lattice(dom.min, size, nrt::Vec<D>::splat(spacing), 0);
  for (int i = 0; i < s.n; ++i)
    for (int a = 0; a < D; ++a)
      s.p.r[i][a] +=
          jitter * dom.cell[a] * (2.0 * hash01(s.p.id[i], static_cast<std::uint64_t>(a)) - 1.0);
  s.moved();
  for (int i = 0; i < s.n; ++i) {
    s.p.v[i] = v_of<D>(s.p.id[i]);
    s.p.w[i] = 1.0 + static_cast<double>(s.p.id[i]);
  }
}

/// Moves every particle by up to `cells` cells (keyed by id and `round`) and confines.
template <class S, int D>
void shake(S& s, const nrt::Domain<D>& dom, double cells, std::uint64_t round) {
  for (int i = 0; i < s.n; ++i)
    for (int a = 0; a < D; ++a)
      s.p.r[i][a] += cells * dom.cell[a] * (2.0 * hash01(s.p.id[i], 100 + round * 7 + a) - 1.0);
  s.moved();
}

template <int D>
nrt::CaseInfo<D> info_of(const nrt::Domain<D>& dom) {
  nrt::CaseInfo<D> info;
  info.domain = dom;
  info.format = nrt::Format::none;
  return info;
}

}  // namespace mpitest
