#pragma once
/// nrt::Neighbours<D>: the cell list over a Domain: cell-sorting of the real particles, ghost
/// entries for periodic images and symmetric mirrors, and the accessors of the generated pair loop.
///
/// Needs: positions inside the box (after `confine`); every interaction radius <= domain.cell.
/// Guarantees:
///   - the grid is the domain's n[0] x ... cells plus one padding layer on every side; cell c has
///     linear index sum_a (k_a + 1) * stride_a (x fastest); real particles lie in interior cells,
///     ghosts only in padding cells; every cell holds a contiguous index range
///     [cell_begin(c), cell_end(c)): real particles [0, n), ghosts [n, n + n_ghost); when no
///     axis has ghosts (all cut-off) the padding cells are empty, consecutive cells' ranges
///     meet, and the ranges are one array of cell starts (4 bytes per cell instead of 8);
///   - `sort` computes the stable permutation by cell (none if already sorted): a counting sort,
///     or, when n is unchanged since the last build and few particles changed cell, a merge of
///     those movers into the kept order that permutes only the index range they displace (the
///     same permutation, so the order stays a function of positions, array order and n only);
///     the cost is then O(n) for the cells' check plus the displaced range, not O(cells);
///   - `build_ghosts` creates, for every real particle in the first or last cell layer of a
///     periodic or symmetric axis, its image across that face, and for corners/edges every
///     combination over the axes involved; a periodic image is shifted by the box length, a
///     mirror image is 2*max - x or 2*min - x; ghosts are sorted by padding cell, in source order
///     within a cell. The ghost list depends only on the particles' cells and the indices of the
///     first/last-layer particles, so it is kept (only positions are recomputed) unless one of
///     those moved or was displaced; its ranges are set over the padding cells only;
///   - `refresh` sets the ghost entries of one array from their sources: vectors flip the
///     component of each mirrored axis, matrices become F M F with F = diag(+-1), antisymmetric
///     fields are negated once per mirrored axis (so a doubly mirrored corner keeps its sign);
///     periodic images are plain copies.
/// MPI later: a halo from another rank is one more kind of ghost (a source in a receive buffer
/// instead of a local index), placed in the padding cells of the rank's sub-box; the index
/// layout, the cell ranges and the generated loops stay as they are.
#include <cstdint>
#include <utility>
#include <vector>

#include "nrt/domain.hpp"
#include "nrt/pair_list.hpp"
#include "nrt/pairs.hpp"
#include "nrt/parallel.hpp"
#include "nrt/verlet.hpp"

namespace nrt {

/// Where a ghost entry comes from: the real particle `src` and the mirrored axes (bit a set:
/// mirrored across axis a). Periodic shifts need no record (positions are set at build).
struct GhostSource {
  int src;
  std::uint32_t mirror;
};

template <int D>
class Neighbours {
 public:
  /// Lays the grid over the domain (once, or again when the domain changes).
  void setup(const Domain<D>& dom);
  const Domain<D>& domain() const { return dom_; }

  /// Cells of r[0, n) and the stable permutation that sorts them by cell: after it, for k in
  /// [perm_begin(), perm_end()), perm()[k - perm_begin()] is the old index of the particle now at
  /// k (every other index stays where it is). Returns false when the order is already sorted
  /// (perm() is then null). When n is unchanged since the last build and few particles changed
  /// cell, the permutation is merged from the movers alone and spans only the indices they
  /// displace; either way it is the same stable sort. The permutation lives in the cells'
  /// storage (or a scratch): it stays valid until build_ghosts, which first sets the (sorted)
  /// cells again.
  bool sort(const Vec<D>* r, int n);
  const int* perm() const {
    return pending_ == Pending::full      ? cell_.data()
           : pending_ == Pending::partial ? perm_.data()
                                          : nullptr;
  }
  int perm_begin() const { return pending_ == Pending::partial ? perm_begin_ : 0; }
  int perm_end() const { return pending_ == Pending::partial ? perm_end_ : n_; }

  /// With r[0, n) sorted (after applying perm): records ghosts and their cells, fills cell ranges
  /// (kept as they are when no particle changed cell since the last build; only the cells
  /// between the lowest and highest cell a particle left or entered are set again; the ghosts are
  /// rebuilt only when a particle of the first or last layer moved or was displaced:
  /// `ghosts_changed()`). Returns the number of ghosts; ghost positions are then written by
  /// `ghost_positions`.
  int build_ghosts(const Vec<D>* r, int n);
  bool ghosts_changed() const { return ghosts_changed_; }
  /// Writes the positions of the ghosts into r[n, n + n_ghost).
  void ghost_positions(Vec<D>* r) const;

  /// Sets the ghost entries a[n + g] from their sources (see the header comment).
  template <class T>
  void refresh(T* a, bool antisymmetric) const;

  // ---- what the generated pair loop calls ----
  int n_real() const { return n_; }
  int n_ghost() const { return static_cast<int>(ghosts_.size()); }
  int cell_of(int i) const { return cell_[i]; }
  int stencil_size() const { return stencil_size_; }
  int stencil(int o) const { return stencil_[o]; }
  int cell_begin(int c) const { return range_[c << pair_shift_]; }
  int cell_end(int c) const { return range_[(c << pair_shift_) + 1]; }
  /// Calls f(j) for every real or ghost index j in the 3^D cells around real particle i
  /// (j == i included; the caller tests the distance).
  template <class F>
  void for_each_candidate(int i, F&& f) const {
    const int c = cell_[i];
    for (int o = 0; o < stencil_size_; ++o) {
      const int cc = c + stencil_[o];
      for (int j = cell_begin(cc), e = cell_end(cc); j < e; ++j) f(j);
    }
  }

  int cells_total() const { return cells_total_; }
  int cells_per_axis(int a) const { return n_cells_[a]; }
  double cell_width(int a) const { return width_[a]; }
  const std::vector<GhostSource>& ghosts() const { return ghosts_; }

  /// How the builds so far found their order (for tests and profiles): a full counting sort,
  /// merged from the movers, or already sorted (including: no particle changed cell).
  struct SortStats {
    long full = 0, merged = 0, in_order = 0;
  };
  const SortStats& sort_stats() const { return stats_; }

 private:
  enum class Pending : std::uint8_t { none, full, partial };
  struct Mover {
    int cell, index, old;  // new cell, array index, the cell at the last build
  };
  int interior_cell(const Vec<D>& x, unsigned& faces) const;
  bool sort_moved(const Vec<D>* r);
  bool counting_sort(const Vec<D>* r);
  bool merge_movers();
  void fix_displaced(const Vec<D>* r);
  void add_ghosts_of(int i);
  void real_ranges(int lo, int hi);
  void moved_ranges();
  void rebuild_ghosts(int n);
  void sorted_cells();

  Domain<D> dom_{};
  int n_cells_[D] = {};
  int stride_[D] = {};
  double width_[D] = {}, inv_width_[D] = {};
  int cells_total_ = 0;
  int stencil_size_ = 0;
  int stencil_[27] = {};
  int n_ = 0;
  Pending pending_ = Pending::none;  // full: cell_ holds sort()'s permutation, not the cells;
                                     // partial: perm_ holds it for [perm_begin_, perm_end_)
  int perm_begin_ = 0, perm_end_ = 0;
  int span_lo_ = 0, span_hi_ = -1;  // the cells whose ranges the next build sets again
  bool span_of_movers_ = false;     // movers_ holds every mover: only their spans are set
  bool ghosts_dirty_ = true, ghosts_changed_ = true;
  int pair_shift_ = 1;  // 1: range_ holds (begin, end) per cell; 0: starts only (no ghosts)
  bool built_ = false, changed_ = true;
  bool awaiting_build_ = false;  // a sort happened, its build_ghosts not yet
  SortStats stats_{};

  std::vector<int> cell_;                      // cell of each real particle (sorted order after
                                               // build_ghosts; the sort permutation in between)
  std::vector<int> range_;                     // begin, end of every cell (2 * cells_total), or the
                                               // starts (cells_total + 1) when there are no ghosts;
                                               // the counting sort's scratch in sort()
  std::vector<std::uint8_t> padding_;          // 1 for the cells of the padding layer (ghosts only)
  std::vector<int> padding_cells_;             // the padding cells in order (when ghosts exist)
  std::vector<Mover> movers_, movers_sorted_;  // particles that changed cell (index order; by cell)
  std::vector<int> perm_;                      // the merged permutation of [perm_begin_, perm_end_)
  std::vector<std::pair<int, int>> spans_;     // cells lo..hi between a mover's old and new cell
  std::vector<std::uint8_t> face_, face_tmp_;  // per particle: 2 bits per axis, low / high layer
                                               // (empty when every axis is cut-off)
  unsigned face_mask_ = 0;                     // the bits of non-cutoff axes
  std::vector<GhostSource> ghosts_;
  std::vector<int> ghost_cell_;          // padding cell of each ghost (build order, then sorted)
  std::vector<std::uint32_t> ghost_op_;  // per axis 2 bits: 0 none, 1 low face, 2 high face
  std::vector<GhostSource> ghost_tmp_;
  std::vector<std::uint32_t> ghost_op_tmp_;
};

extern template class Neighbours<1>;
extern template class Neighbours<2>;
extern template class Neighbours<3>;

namespace detail {
inline double ghost_value(double v, std::uint32_t, bool negate) {
  return negate ? -v : v;
}
template <int D>
inline Vec<D> ghost_value(Vec<D> v, std::uint32_t mirror, bool negate) {
  for (int a = 0; a < D; ++a)
    if ((mirror >> a & 1u) != 0u) v[a] = -v[a];
  return negate ? -v : v;
}
template <int D>
inline Mat<D> ghost_value(Mat<D> m, std::uint32_t mirror, bool negate) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
      if (((mirror >> r) ^ (mirror >> c)) & 1u) m(r, c) = -m(r, c);
  return negate ? -m : m;
}
template <class T>
inline T ghost_value(T v, std::uint32_t, bool) {  // integers (id, gid): plain copies
  return v;
}
}  // namespace detail

template <int D>
template <class T>
void Neighbours<D>::refresh(T* a, bool antisymmetric) const {
  const int ng = n_ghost();
  T* out = a + n_;
  const GhostSource* gs = ghosts_.data();
  parallel_run(ng > 8192, [&] {
#pragma omp for schedule(static) nowait
    for (int g = 0; g < ng; ++g) {
      const std::uint32_t m = gs[g].mirror;
      const bool negate = antisymmetric && (__builtin_popcount(m) & 1);
      out[g] = detail::ghost_value(a[gs[g].src], m, negate);
    }
  });
}

}  // namespace nrt
