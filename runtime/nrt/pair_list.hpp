#pragma once
/// nrt::PairList: the candidates of every real particle, taken once from a cell list and then
/// read by every pair pass that runs before the positions change again (generated code builds
/// it before the first neighbour pass of such a group, see nautc/codegen/step.cpp).
///
/// Needs: a neighbour structure NB with the accessors of the generated cell loop (cell_of,
/// stencil_size, stencil, cell_begin, cell_end: nrt::Neighbours<D>, nrt::mpi::Halo<D>) and the
/// positions of its real and ghost entries.
/// Guarantees: after build(nb, r, n, reach2), the entries [begin(i), end(i)) of particle i are
/// exactly the j of the cell loop of i with |r_j - r_i|^2 < reach2 (j == i included), in the
/// cell loop's order (stencil offset, then index in the cell). A pass that reads them with its
/// own reach test (reach <= the list's) therefore sums the same terms in the same order as the
/// cell loop: results are bit-identical to scanning the cells. Storage is a fixed number of
/// slots per particle, grown (and the list rebuilt) when a particle has more candidates.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "nrt/tensor.hpp"

namespace nrt {

class PairList {
 public:
  template <class NB, class V>
  void build(const NB& nb, const V* r, int n, double reach2) {
    n_ = n;
    if (slots_ < 8) slots_ = 8;
    for (;;) {
      count_.resize(static_cast<std::size_t>(n));
      index_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(slots_));
      int most = 0;
      const int slots = slots_;
      int* idx = index_.data();
      int* cnt = count_.data();
#pragma omp parallel for schedule(static) reduction(max : most) if (n > 4096)
      for (int i = 0; i < n; ++i) {
        const int c = fill(nb, r, i, reach2, idx + static_cast<std::size_t>(i) * slots, slots);
        cnt[i] = c;
        most = std::max(most, c);
      }
      if (most < slots_) return;
      slots_ = (most + 8) / 8 * 8 + 8;  // room for growth: rebuild with more slots
    }
  }

  // ---- a pass that scans the cells itself records its candidates as it goes ----
  /// Room for n particles at the current slot count (the entries are then written through
  /// slots_of / set_count, with the same branch-free cursor as `fill`).
  void start(int n) {
    n_ = n;
    if (slots_ < 8) slots_ = 8;
    count_.resize(static_cast<std::size_t>(n));
    index_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(slots_));
  }
  int* slots_of(int i) {
    return index_.data() + static_cast<std::size_t>(i) * slots_;
  }
  void set_count(int i, int c) {
    count_[i] = c;
  }
  /// True when every particle's candidates fit; otherwise the slot count is raised (the caller
  /// then calls build(), which records them again).
  bool complete() {
    int most = 0;
    for (int i = 0; i < n_; ++i) most = std::max(most, count_[i]);
    if (most < slots_) return true;
    slots_ = (most + 8) / 8 * 8 + 8;
    return false;
  }

  int begin(int i) const {
    return i * slots_;
  }
  int end(int i) const {
    return i * slots_ + count_[i];
  }
  int at(int k) const {
    return index_[k];
  }
  int slots() const {
    return slots_;
  }
  int count(int i) const {
    return count_[i];
  }
  int size() const {
    return n_;
  }

 private:
  /// Writes the candidates of i into out[0, slots) without a branch on the distance (a slot is
  /// written for every candidate, the cursor advances only for the kept ones; writes past the
  /// last slot land in it). Returns the number kept (valid only when < slots).
  template <class NB, class V>
  static int fill(const NB& nb, const V* r, int i, double reach2, int* out, int slots) {
    const V ri = r[i];
    const int ci = nb.cell_of(i);
    int c = 0;
    for (int o = 0; o < nb.stencil_size(); ++o) {
      const int cell = ci + nb.stencil(o);
      for (int j = nb.cell_begin(cell), e = nb.cell_end(cell); j < e; ++j) {
        const V d = r[j] - ri;
        out[std::min(c, slots - 1)] = j;
        c += dot(d, d) < reach2 ? 1 : 0;
      }
    }
    return c;
  }

  int n_ = 0, slots_ = 0;
  std::vector<int> count_;
  std::vector<int> index_;
};

}  // namespace nrt
