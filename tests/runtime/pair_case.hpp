#pragma once
/// The random particle states of the pair-list tests (pairs_test.cpp, half_cells_test.cpp): a
/// box with a periodic, a symmetric and a cut-off axis, so the lists hold periodic images and
/// mirrors.
#include <random>

#include "nrt/case.hpp"

namespace naut::test {

struct Case3 {
  static constexpr int dim = 3;
  struct Fields : nrt::Particles<3> {
    template <class F>
    void visit(F&&) {}
  };
  struct Globals {
    double dt = 1.0;
    template <class F>
    void visit(F&& f) {
      f("dt", dt, nrt::GlobalKind::var);
    }
  };
};

/// A state with `n` random particles in a box with one periodic, one symmetric and one cutoff
/// axis (so the list sees periodic images and mirrors), plus a dense clump of `clump` particles,
/// in cells of `cell`.
inline void fill(nrt::State<Case3>& s, int n, int clump, unsigned seed, double cell = 0.2) {
  nrt::CaseInfo<3> info;
  info.domain.min = nrt::Vec<3>{0.0, 0.0, 0.0};
  info.domain.max = nrt::Vec<3>{1.0, 1.1, 0.9};
  info.domain.cell = nrt::Vec<3>::splat(cell);
  info.domain.boundary[0] = nrt::Boundary::periodic;
  info.domain.boundary[1] = nrt::Boundary::symmetric;
  info.domain.boundary[2] = nrt::Boundary::cutoff;
  s.setup(info);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int total = n + clump;
  s.resize_arrays(total);
  s.n = total;
  for (int i = 0; i < total; ++i) {
    const double f = i < n ? 1.0 : 0.01;  // the clump: a 0.01-wide cube near the origin
    s.p.r[i] = nrt::Vec<3>{f * u(gen) * 0.999, f * u(gen) * 1.099, f * u(gen) * 0.899};
    s.p.id[i] = i;
    s.p.gid[i] = 0;
  }
  s.next_id = total;
  s.stale = true;
}

}  // namespace naut::test
