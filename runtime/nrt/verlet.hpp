#pragma once
/// nrt::VerletList<D>: a pair list with a skin, kept (with the cell order and the ghosts) across
/// position updates until some particle has moved more than skin/2 from where it was when the
/// list was built; generated cases use it when every interaction radius is a constant or a
/// param (nautc/codegen/step.cpp).
///
/// The skin is not a tuning knob of its own: it is what the grid leaves over the largest
/// interaction radius, skin = min_a cell_width(a) - reach_max (a larger domain `cell` gives a
/// larger skin; with skin <= 0 the list is rebuilt after every position update).
///
/// Needs: a State whose Fields hold a hidden vector field `ref` (the list's reference positions,
/// written to snapshots like any field); `moved` after every s.moved(), `prepare` before every
/// neighbour pass, both with the same reach_max.
/// Guarantees:
///   - the list holds every pair within cell_width of the reference positions, so a pass that
///     tests its own radius sees every pair within that radius now (each end moved < skin/2);
///     periodic images and mirrors are the ghosts of the reference cells, their positions are
///     rewritten from the current r after every kept update;
///   - the list, the cell order and the ghosts are a function of (array order, r, ref, n) only:
///     a rebuild starts from `ref` (no new order: the arrays are already sorted by the cells of
///     ref) whenever every particle is within skin/2 of its reference position, else from r (a
///     new sort, then ref = r). Keeping the list equals rebuilding it from ref, so a run
///     restarted from a snapshot, or a step retried from a backup, sums in the same order as
///     the uninterrupted run, on any thread count.
#include <algorithm>
#include <vector>

#include "nrt/pair_list.hpp"
#include "nrt/parallel.hpp"
#include "nrt/tensor.hpp"

namespace nrt {

template <int D>
class VerletList {
 public:
  /// After s.moved(): keeps the list when no particle was removed and every one is within
  /// skin/2 of its reference position (the grid is then not stale and the ghosts are moved).
  template <class S>
  void moved(S& s, std::vector<Vec<D>>& r, const std::vector<Vec<D>>& ref, double reach_max) {
    if (valid_ && s.n == n_ && near_reference(s, r, ref, reach_max)) {
      s.stale = false;
      s.grid().ghost_positions(r.data());
      ++kept_;
    } else {
      valid_ = false;
    }
  }

  /// Before a neighbour pass: the list, rebuilt first when it is not valid or the runtime
  /// rebuilt the grid (a restart, a restored backup, new particles).
  /// `self`: whether j == i is an entry, `half`: only the entries j > i (PairList::build; every
  /// pass of the step visits each pair once, nrt/half_cells.hpp); the same values on every call
  /// of a run.
  template <class S>
  const PairList& prepare(S& s, std::vector<Vec<D>>& r, std::vector<Vec<D>>& ref, double reach_max,
                          bool self = true, bool half = false) {
    if (valid_ && !s.stale) return list_;
    const bool from_ref = near_reference(s, r, ref, reach_max);
    s.stale = true;
    if (from_ref) {
      r.swap(ref);  // the grid and the list from the reference positions
      const auto& nb = s.neighbours();
      list_.build(nb, r.data(), s.n, square(list_reach(nb)), self, half);
      r.swap(ref);
      nb.ghost_positions(r.data());
    } else {
      const auto& nb = s.neighbours();
      std::copy(r.begin(), r.begin() + s.n, ref.begin());
      list_.build(nb, r.data(), s.n, square(list_reach(nb)), self, half);
    }
    valid_ = true;
    n_ = s.n;
    ++builds_;
    return list_;
  }

  const PairList& list() const { return list_; }
  long builds() const { return builds_; }  ///< list builds so far (for tests and profiles)
  long kept() const { return kept_; }      ///< position updates that kept the list

  /// The list's radius: the smallest cell width (every pair closer than it is in the stencil).
  template <class NB>
  static double list_reach(const NB& nb) {
    double w = nb.cell_width(0);
    for (int a = 1; a < D; ++a) w = std::min(w, nb.cell_width(a));
    return w;
  }

 private:
  static double square(double x) { return x * x; }

  /// True when the skin is positive and every real particle is within 0.49 skin of its
  /// reference position (0.49: a margin for rounding in the distance tests).
  template <class S>
  static bool near_reference(S& s, const std::vector<Vec<D>>& r, const std::vector<Vec<D>>& ref,
                             double reach_max) {
    const double skin = list_reach(s.grid()) - reach_max;
    if (!(skin > 0.0)) return false;
    const double limit = square(0.49 * skin);
    const int n = s.n;
    const Vec<D>* x = r.data();
    const Vec<D>* x0 = ref.data();
    const unsigned far = parallel_or(n > 8192, [&](unsigned& out) {
#pragma omp for schedule(static) nowait
      for (int i = 0; i < n; ++i) {
        const Vec<D> d = x[i] - x0[i];
        out |= dot(d, d) < limit ? 0u : 1u;  // NaN reference: far
      }
    });
    return far == 0u;
  }

  PairList list_;
  bool valid_ = false;
  int n_ = -1;
  long builds_ = 0, kept_ = 0;
};

}  // namespace nrt
