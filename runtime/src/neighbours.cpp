// nrt::Neighbours<D>: grid set-up, counting sort, ghost construction (instantiated for D = 1, 2,
// 3).
#include "nrt/neighbours.hpp"

#include <algorithm>

namespace nrt {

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
  perm_pending_ = false;
  cell_.clear();
  for (int c = 0; c < static_cast<int>(padding_.size()); ++c) {
    int rest = c;
    for (int a = D - 1; a >= 0; --a) {
      const int k = rest / stride_[a] - 1;
      rest %= stride_[a];
      if (k < 0 || k >= n_cells_[a]) padding_[c] = 1;
    }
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
  if (perm_pending_) sorted_cells();
  // The previous build's cells (in the current array order) tell whether anything changed; the
  // new ones overwrite them in place.
  bool changed = !built_ || n != n_;
  const int before = changed ? 0 : n;
  const bool faces_used = face_mask_ != 0;  // all cut-off: no ghosts, no face bits kept
  cell_.resize(n);
  face_.resize(faces_used ? n : 0);
  n_ = n;
  bool sorted = true;
  int prev = -1;
  for (int i = 0; i < n; ++i) {
    unsigned faces;
    const int c = interior_cell(r[i], faces);
    changed = changed || (i < before && cell_[i] != c);
    cell_[i] = c;
    if (faces_used) face_[i] = static_cast<std::uint8_t>(faces & face_mask_);
    sorted = sorted && c >= prev;
    prev = c;
  }
  changed_ = changed;
  if (sorted) return false;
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
  perm_pending_ = true;
  if (faces_used) {
    face_tmp_.resize(n);
    for (int k = 0; k < n; ++k) face_tmp_[k] = face_[perm[k]];
    face_.swap(face_tmp_);
  }
  return true;
}

/// After a sort that permuted: the sorted cells are the cells in order, each repeated by its
/// count (cnt[c], kept in range_, is now the end of cell c).
template <int D>
void Neighbours<D>::sorted_cells() {
  const int* cnt = range_.data();
  for (int c = 0, k = 0; c < cells_total_; ++c)
    for (; k < cnt[c]; ++k) cell_[k] = c;
  perm_pending_ = false;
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
int Neighbours<D>::build_ghosts(const Vec<D>*, int n) {
  if (perm_pending_) sorted_cells();
  n_ = n;
  if (built_ && !changed_) return n_ghost();  // same cells: same ghosts and cell ranges
  built_ = true;
  ghosts_.clear();
  ghost_op_.clear();
  if (face_mask_ != 0)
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
  ghost_ranges(n, ng);
  return ng;
}

/// The cell ranges: reals occupy interior cells, ghosts padding cells (two running offsets).
template <int D>
void Neighbours<D>::ghost_ranges(int n, int ng) {
  int* rg = range_.data();
  if (pair_shift_ == 0) {  // no ghosts: the starts of the cells, counted in the next slot
    std::fill(rg, rg + cells_total_ + 1, 0);
    for (int i = 0; i < n; ++i) ++rg[cell_[i] + 1];
    for (int c = 0; c < cells_total_; ++c) rg[c + 1] += rg[c];
    return;
  }
  // The counts are taken in the end slots, then turned into ranges in place.
  for (int c = 0; c < cells_total_; ++c) rg[2 * c + 1] = 0;
  for (int i = 0; i < n; ++i) ++rg[2 * cell_[i] + 1];
  for (int g = 0; g < ng; ++g) ++rg[2 * ghost_cell_[g] + 1];
  int real_at = 0, ghost_at = n;
  for (int c = 0; c < cells_total_; ++c) {
    int& at = padding_[c] ? ghost_at : real_at;
    const int count = rg[2 * c + 1];
    rg[2 * c] = at;
    at += count;
    rg[2 * c + 1] = at;
  }
  // Ghosts in cell order (stable: source order within a cell); the begin slots of the padding
  // cells are the write cursors, set back from the ends afterwards.
  ghost_tmp_.resize(ng);
  ghost_op_tmp_.resize(ng);
  for (int g = 0; g < ng; ++g) {
    const int k = rg[2 * ghost_cell_[g]]++ - n;
    ghost_tmp_[k] = ghosts_[g];
    ghost_op_tmp_[k] = ghost_op_[g];
  }
  ghost_at = n;
  for (int c = 0; c < cells_total_; ++c) {
    if (!padding_[c]) continue;
    rg[2 * c] = ghost_at;
    ghost_at = rg[2 * c + 1];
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
