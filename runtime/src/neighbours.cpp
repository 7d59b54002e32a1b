// nrt::Neighbours<D>: grid set-up, counting sort, ghost construction (instantiated for D = 1, 2,
// 3).
#include "nrt/neighbours.hpp"

#include <algorithm>

namespace nrt {

namespace {
/// interior_cell's cell without the face bits, from local copies of the grid's constants and
/// without branches (the same cell for every x, NaN included: cell 0 on that axis).
template <int D>
struct CellMap {
  double min[D], inv[D], top[D];
  int stride[D];
  int cell(const Vec<D>& x) const {
    int c = 0;
    for (int a = 0; a < D; ++a) {
      const double s = (x[a] - min[a]) * inv[a];
      const double t = s >= 0.0 ? s : 0.0;
      c += (static_cast<int>(t < top[a] ? t : top[a]) + 1) * stride[a];
    }
    return c;
  }
};
}  // namespace

template <int D>
void Neighbours<D>::setup(const Domain<D>& dom) {
  dom_ = dom;
  cells_total_ = 1;
  for (int a = 0; a < D; ++a) {
    n_cells_[a] = dom.cells(a);
    width_[a] = (dom.max[a] - dom.min[a]) / n_cells_[a];
    inv_width_[a] = 1.0 / width_[a];
    stride_[a] = cells_total_;
    cells_total_ *= n_cells_[a] + 2;
  }
  stencil_size_ = 1;
  for (int a = 0; a < D; ++a) stencil_size_ *= 3;
  for (int o = 0; o < stencil_size_; ++o) {
    int rest = o, off = 0;
    for (int a = 0; a < D; ++a) {
      off += (rest % 3 - 1) * stride_[a];
      rest /= 3;
    }
    stencil_[o] = off;
  }
  face_mask_ = 0;
  for (int a = 0; a < D; ++a)
    if (dom.boundary[a] != Boundary::cutoff) face_mask_ |= 3u << (2 * a);
  // Without ghosts every padding cell is empty: cell c ends where cell c + 1 begins.
  pair_shift_ = face_mask_ != 0 ? 1 : 0;
  const auto cells = static_cast<std::size_t>(cells_total_);
  std::vector<int>(pair_shift_ != 0 ? 2 * cells : cells + 1, 0).swap(range_);
  std::vector<std::uint8_t>(pair_shift_ != 0 ? cells : 0, 0).swap(padding_);
  built_ = false;
  awaiting_build_ = false;
  pending_ = Pending::none;
  cell_.clear();
  padding_cells_.clear();
  for (int c = 0; c < static_cast<int>(padding_.size()); ++c) {
    int rest = c;
    for (int a = D - 1; a >= 0; --a) {
      const int k = rest / stride_[a] - 1;
      rest %= stride_[a];
      if (k < 0 || k >= n_cells_[a]) padding_[c] = 1;
    }
    if (padding_[c]) padding_cells_.push_back(c);
  }
  n_ = 0;
}

template <int D>
__attribute__((always_inline)) inline int Neighbours<D>::interior_cell(const Vec<D>& x,
                                                                       unsigned& faces) const {
  int c = 0;
  faces = 0;
  for (int a = 0; a < D; ++a) {
    const double s = (x[a] - dom_.min[a]) * inv_width_[a];
    int k = 0;
    if (s >= n_cells_[a]) {
      k = n_cells_[a] - 1;
    } else if (s >= 0.0) {
      k = static_cast<int>(s);
    }
    c += (k + 1) * stride_[a];
    faces |= (k == 0 ? 1u : 0u) << (2 * a);
    faces |= (k == n_cells_[a] - 1 ? 2u : 0u) << (2 * a);
  }
  return c;
}

template <int D>
bool Neighbours<D>::sort(const Vec<D>* r, int n) {
  if (pending_ == Pending::full) sorted_cells();
  pending_ = Pending::none;
  // Without a build_ghosts since the last sort, cell_ is not the last build's: start afresh.
  if (awaiting_build_) built_ = false;
  awaiting_build_ = true;
  if (built_ && n == n_) return sort_moved(r);
  const bool faces_used = face_mask_ != 0;  // all cut-off: no ghosts, no face bits kept
  cell_.resize(n);
  face_.resize(faces_used ? n : 0);
  n_ = n;
  bool sorted = true;
  int prev = -1;
  for (int i = 0; i < n; ++i) {
    unsigned faces;
    const int c = interior_cell(r[i], faces);
    cell_[i] = c;
    if (faces_used) face_[i] = static_cast<std::uint8_t>(faces & face_mask_);
    sorted = sorted && c >= prev;
    prev = c;
  }
  changed_ = ghosts_dirty_ = true;
  span_lo_ = 0;
  span_hi_ = cells_total_ - 1;
  span_of_movers_ = false;
  if (sorted) ++stats_.in_order;
  return sorted ? false : counting_sort(r);
}

/// The same n as the last build, whose (sorted) cells are still in cell_: the particles whose
/// cell changed are the movers; when they are few, the new order is the old one with the movers
/// taken out and merged back in by (cell, index), which is the stable sort by cell.
template <int D>
bool Neighbours<D>::sort_moved(const Vec<D>* r) {
  const int n = n_;
  const bool faces_used = face_mask_ != 0;
  const std::size_t limit = static_cast<std::size_t>(n / 32 + 16);  // 12 B each: <= 0.4 B/particle
  movers_.clear();
  int moved = 0, prev = -1, prev_kept = -1;
  bool sorted = true, kept_sorted = true, dirty = false;
  int lo = cells_total_, hi = -1;
  CellMap<D> map;
  for (int a = 0; a < D; ++a) {
    map.min[a] = dom_.min[a];
    map.inv[a] = inv_width_[a];
    map.top[a] = n_cells_[a] - 1;
    map.stride[a] = stride_[a];
  }
  int* cell = cell_.data();
  for (int i = 0; i < n; ++i) {
    const int c = map.cell(r[i]);
    const int old = cell[i];
    if (c != old) [[unlikely]] {
      ++moved;
      if (movers_.size() < limit) movers_.push_back(Mover{c, i, old});
      lo = std::min(lo, std::min(c, old));
      hi = std::max(hi, std::max(c, old));
      cell[i] = c;
      if (faces_used) {
        unsigned faces;
        interior_cell(r[i], faces);
        const auto f = static_cast<std::uint8_t>(faces & face_mask_);
        dirty = dirty || face_[i] != 0 || f != 0;
        face_[i] = f;
      }
    } else {
      kept_sorted = kept_sorted && old >= prev_kept;
      prev_kept = old;
    }
    sorted = sorted && c >= prev;
    prev = c;
  }
  changed_ = moved > 0;
  ghosts_dirty_ = dirty;
  span_lo_ = lo;
  span_hi_ = hi;
  span_of_movers_ = static_cast<std::size_t>(moved) <= limit;
  if (sorted) {
    ++stats_.in_order;
    return false;
  }
  if (static_cast<std::size_t>(moved) > limit || !kept_sorted) {
    ghosts_dirty_ = true;
    span_lo_ = 0;
    span_hi_ = cells_total_ - 1;
    span_of_movers_ = false;
    return counting_sort(r);
  }
  return merge_movers();
}

/// The full stable counting sort of the cells in cell_ (unsorted).
template <int D>
bool Neighbours<D>::counting_sort(const Vec<D>* r) {
  const int n = n_;
  // Unsorted means some cell changed, so the cell ranges are rebuilt (build_ghosts): their
  // storage is the counting sort's scratch here, and it keeps the cells' ends until then.
  int* cnt = range_.data();  // cells_total + 1 entries (both layouts)
  std::fill(cnt, cnt + cells_total_ + 1, 0);
  for (int i = 0; i < n; ++i) ++cnt[cell_[i] + 1];
  for (int c = 0; c < cells_total_; ++c) cnt[c + 1] += cnt[c];
  // The permutation overwrites the cells: each cell is computed again from r (the same
  // function of the same position, so the same cell).
  int* perm = cell_.data();
  for (int i = 0; i < n; ++i) {
    unsigned faces;
    perm[cnt[interior_cell(r[i], faces)]++] = i;
  }
  pending_ = Pending::full;
  ++stats_.full;
  if (face_mask_ != 0) {
    face_tmp_.resize(n);
    for (int k = 0; k < n; ++k) face_tmp_[k] = face_[perm[k]];
    face_.swap(face_tmp_);
  }
  return true;
}

/// The stable sort from the movers (cell_ holds every particle's new cell, the non-movers'
/// in order): the non-movers in order with the movers, sorted by (cell, index), merged in.
/// Only the displaced range [perm_begin_, perm_end_) is recorded.
template <int D>
bool Neighbours<D>::merge_movers() {
  movers_sorted_ = movers_;
  std::sort(movers_sorted_.begin(), movers_sorted_.end(), [](const Mover& a, const Mover& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.index < b.index;
  });
  perm_.clear();  // grows to the longest displaced range seen
  const std::size_t m = movers_.size();
  // Before the first mover every index is a non-mover in order; those not after the smallest
  // mover's key (cell, index) stay where they are: the merge starts there.
  const int first = movers_.front().index;
  const int* cell = cell_.data();
  const int start =
      static_cast<int>(std::upper_bound(cell, cell + first, movers_sorted_.front().cell) - cell);
  std::size_t next = 0, s = 0;
  int k = start, lo = -1, hi = 0;
  auto emit = [&](int src) {
    if (src != k) {
      if (lo < 0) lo = k;
      hi = k + 1;
    }
    if (lo >= 0) perm_.push_back(src);
    ++k;
  };
  for (int i = start; i < n_; ++i) {
    if (next < m && movers_[next].index == i) {
      ++next;
      continue;
    }
    if (next == m && s == m) break;  // every mover placed: the rest stays (k == i)
    const int c = cell[i];
    while (s < m && (movers_sorted_[s].cell < c ||
                     (movers_sorted_[s].cell == c && movers_sorted_[s].index < i)))
      emit(movers_sorted_[s++].index);
    emit(i);
  }
  while (s < m) emit(movers_sorted_[s++].index);
  if (lo < 0) return false;  // (cannot happen: unsorted cells need a permutation)
  perm_.resize(static_cast<std::size_t>(hi - lo));  // the identity tail is left out
  perm_begin_ = lo;
  perm_end_ = hi;
  pending_ = Pending::partial;
  ++stats_.merged;
  return true;
}

/// After a merged permutation was applied: the cells and face bits of the displaced range,
/// from the positions now there (the same function of the same position, so the same cells).
template <int D>
void Neighbours<D>::fix_displaced(const Vec<D>* r) {
  const bool faces_used = face_mask_ != 0;
  bool dirty = ghosts_dirty_;
  for (int k = perm_begin_; k < perm_end_; ++k) {
    unsigned faces;
    cell_[k] = interior_cell(r[k], faces);
    if (!faces_used) continue;
    face_[k] = static_cast<std::uint8_t>(faces & face_mask_);
    dirty = dirty || face_[k] != 0;  // a ghost source's index changed
  }
  ghosts_dirty_ = dirty;
  pending_ = Pending::none;
}

/// After a sort that permuted: the sorted cells are the cells in order, each repeated by its
/// count (cnt[c], kept in range_, is now the end of cell c).
template <int D>
void Neighbours<D>::sorted_cells() {
  const int* cnt = range_.data();
  for (int c = 0, k = 0; c < cells_total_; ++c)
    for (; k < cnt[c]; ++k) cell_[k] = c;
  pending_ = Pending::none;
}

template <int D>
void Neighbours<D>::add_ghosts_of(int i) {
  // Per axis the faces this particle is imaged across (its cell is in the first / last layer).
  const unsigned bits = face_[i];
  if (bits == 0) return;
  unsigned faces[D];
  for (int a = 0; a < D; ++a) faces[a] = (bits >> (2 * a)) & 3u;
  // Every combination of (none | low | high) per axis, except all-none: an odometer over the
  // choices each axis allows.
  unsigned choice[D] = {};
  for (;;) {
    int a = 0;
    for (; a < D; ++a) {  // next combination
      unsigned c = choice[a] + 1;
      while (c <= 2 && !(faces[a] & c)) ++c;
      if (c <= 2) {
        choice[a] = c;
        break;
      }
      choice[a] = 0;
    }
    if (a == D) return;
    std::uint32_t op = 0, mirror = 0;
    for (int b = 0; b < D; ++b) {
      op |= choice[b] << (2 * b);
      if (choice[b] != 0 && dom_.boundary[b] == Boundary::symmetric) mirror |= 1u << b;
    }
    ghosts_.push_back(GhostSource{i, mirror});
    ghost_op_.push_back(op);
  }
}

template <int D>
int Neighbours<D>::build_ghosts(const Vec<D>* r, int n) {
  if (pending_ == Pending::full) sorted_cells();
  if (pending_ == Pending::partial) fix_displaced(r);
  awaiting_build_ = false;
  n_ = n;
  ghosts_changed_ = false;
  if (built_ && !changed_) return n_ghost();  // same cells: same ghosts and cell ranges
  if (!built_) {
    ghosts_dirty_ = true;
    span_lo_ = 0;
    span_hi_ = cells_total_ - 1;
    span_of_movers_ = false;
  }
  built_ = true;
  if (span_of_movers_) {
    moved_ranges();
  } else if (span_lo_ <= span_hi_) {
    real_ranges(span_lo_, span_hi_);
  }
  if (ghosts_dirty_) rebuild_ghosts(n);
  ghosts_changed_ = ghosts_dirty_;
  ghosts_dirty_ = false;
  return n_ghost();
}

/// The ranges of the interior cells lo..hi from the sorted cells (the other cells' ranges are
/// unchanged: the counts of the cells before lo and their total up to hi are).
template <int D>
void Neighbours<D>::real_ranges(int lo, int hi) {
  int* rg = range_.data();
  const int* cell = cell_.data();
  int k = static_cast<int>(std::lower_bound(cell, cell + n_, lo) - cell);
  if (pair_shift_ == 0) {  // no ghosts: the starts of the cells
    for (int c = lo; c <= hi; ++c) {
      rg[c] = k;
      while (k < n_ && cell[k] == c) ++k;
    }
    rg[hi + 1] = k;
    return;
  }
  for (int c = lo; c <= hi; ++c) {
    if (padding_[c]) continue;
    rg[2 * c] = k;
    while (k < n_ && cell[k] == c) ++k;
    rg[2 * c + 1] = k;
  }
}

/// The ranges of the cells between each mover's old and new cell (the union of those spans):
/// a cell outside them has the same count and the same number of particles before it.
template <int D>
void Neighbours<D>::moved_ranges() {
  spans_.clear();
  for (const Mover& m : movers_)
    spans_.emplace_back(std::min(m.cell, m.old), std::max(m.cell, m.old));
  std::sort(spans_.begin(), spans_.end());
  std::size_t k = 0;
  while (k < spans_.size()) {
    int lo = spans_[k].first, hi = spans_[k].second;
    for (++k; k < spans_.size() && spans_[k].first <= hi + 1; ++k)
      hi = std::max(hi, spans_[k].second);
    real_ranges(lo, hi);
  }
}

/// The ghosts of every particle in a first or last layer, their cells, and the ranges of the
/// padding cells (ghosts in cell order; stable: source order within a cell).
template <int D>
void Neighbours<D>::rebuild_ghosts(int n) {
  ghosts_.clear();
  ghost_op_.clear();
  if (face_mask_ == 0) return;
  for (int i = 0; i < n; ++i)
    if (face_[i] != 0) add_ghosts_of(i);
  const int ng = static_cast<int>(ghosts_.size());
  // Cell of each ghost: the source's cell moved into the padding layer across each face: a mirror
  // image one layer out, a periodic image n cells over (low face -> beyond the high face).
  ghost_cell_.resize(ng);
  for (int g = 0; g < ng; ++g) {
    int c = cell_[ghosts_[g].src];
    for (int a = 0; a < D; ++a) {
      const unsigned choice = (ghost_op_[g] >> (2 * a)) & 3u;
      if (choice == 0) continue;
      const int step = dom_.boundary[a] == Boundary::periodic ? n_cells_[a] : -1;
      c += (choice == 1 ? step : -step) * stride_[a];
    }
    ghost_cell_[g] = c;
  }
  // The counts are taken in the end slots, then turned into ranges in place.
  int* rg = range_.data();
  for (const int c : padding_cells_) rg[2 * c + 1] = 0;
  for (int g = 0; g < ng; ++g) ++rg[2 * ghost_cell_[g] + 1];
  int at = n;
  for (const int c : padding_cells_) {
    const int count = rg[2 * c + 1];
    rg[2 * c] = at;
    at += count;
    rg[2 * c + 1] = at;
  }
  // The begin slots are the write cursors, set back from the ends afterwards.
  ghost_tmp_.resize(ng);
  ghost_op_tmp_.resize(ng);
  for (int g = 0; g < ng; ++g) {
    const int k = rg[2 * ghost_cell_[g]]++ - n;
    ghost_tmp_[k] = ghosts_[g];
    ghost_op_tmp_[k] = ghost_op_[g];
  }
  at = n;
  for (const int c : padding_cells_) {
    rg[2 * c] = at;
    at = rg[2 * c + 1];
  }
  ghosts_.swap(ghost_tmp_);
  ghost_op_.swap(ghost_op_tmp_);
}

template <int D>
void Neighbours<D>::ghost_positions(Vec<D>* r) const {
  const int ng = n_ghost();
  for (int g = 0; g < ng; ++g) {
    Vec<D> x = r[ghosts_[g].src];
    for (int a = 0; a < D; ++a) {
      const unsigned choice = (ghost_op_[g] >> (2 * a)) & 3u;
      if (choice == 0) continue;
      const double lo = dom_.min[a], hi = dom_.max[a];
      if (dom_.boundary[a] == Boundary::periodic) {
        x[a] = choice == 1 ? x[a] + (hi - lo) : x[a] - (hi - lo);
      } else {
        x[a] = choice == 1 ? 2.0 * lo - x[a] : 2.0 * hi - x[a];
      }
    }
    r[n_ + g] = x;
  }
}

template class Neighbours<1>;
template class Neighbours<2>;
template class Neighbours<3>;

}  // namespace nrt
