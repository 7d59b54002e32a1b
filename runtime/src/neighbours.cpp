// nrt::Neighbours<D>: grid set-up, counting sort, ghost construction (instantiated for D = 1, 2, 3).
#include "nrt/neighbours.hpp"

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
  range_.assign(2 * static_cast<std::size_t>(cells_total_), 0);
  count_.assign(static_cast<std::size_t>(cells_total_) + 1, 0);
  padding_.assign(static_cast<std::size_t>(cells_total_), 0);
  for (int c = 0; c < cells_total_; ++c) {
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
int Neighbours<D>::interior_cell(const Vec<D>& x) const {
  int c = 0;
  for (int a = 0; a < D; ++a) {
    const double s = (x[a] - dom_.min[a]) * inv_width_[a];
    int k = 0;
    if (s >= n_cells_[a]) {
      k = n_cells_[a] - 1;
    } else if (s >= 0.0) {
      k = static_cast<int>(s);
    }
    c += (k + 1) * stride_[a];
  }
  return c;
}

template <int D>
bool Neighbours<D>::sort(const Vec<D>* r, int n) {
  n_ = n;
  cell_.resize(n);
  int* cnt = count_.data();
  for (int c = 0; c <= cells_total_; ++c) cnt[c] = 0;
  bool sorted = true;
  int prev = -1;
  for (int i = 0; i < n; ++i) {
    const int c = interior_cell(r[i]);
    cell_[i] = c;
    sorted = sorted && c >= prev;
    prev = c;
    ++cnt[c + 1];
  }
  for (int c = 0; c < cells_total_; ++c) cnt[c + 1] += cnt[c];
  if (sorted) {
    perm_.clear();
    return false;
  }
  perm_.resize(n);
  for (int i = 0; i < n; ++i) perm_[cnt[cell_[i]]++] = i;
  // cell_ in the new order: cells are non-decreasing; rebuild it from the permutation.
  cell_tmp_.swap(cell_);
  cell_.resize(n);
  for (int k = 0; k < n; ++k) cell_[k] = cell_tmp_[perm_[k]];
  return true;
}

template <int D>
void Neighbours<D>::add_ghosts_of(int i, const Vec<D>& x) {
  // Per axis the faces this particle is imaged across: bit 0 low face, bit 1 high face.
  unsigned faces[D];
  bool any = false;
  for (int a = 0; a < D; ++a) {
    faces[a] = 0;
    if (dom_.boundary[a] == Boundary::cutoff) continue;
    if (x[a] - dom_.min[a] < dom_.cell[a]) faces[a] |= 1u;
    if (dom_.max[a] - x[a] < dom_.cell[a]) faces[a] |= 2u;
    any = any || faces[a] != 0;
  }
  if (!any) return;
  // Enumerate every combination of (none | low | high) per axis, except all-none.
  int total = 1;
  for (int a = 0; a < D; ++a) total *= 3;
  for (int combo = 1; combo < total; ++combo) {
    int rest = combo;
    std::uint32_t op = 0, mirror = 0;
    bool ok = true;
    for (int a = 0; a < D && ok; ++a) {
      const unsigned choice = static_cast<unsigned>(rest % 3);  // 0 none, 1 low, 2 high
      rest /= 3;
      if (choice == 0) continue;
      if (!(faces[a] & choice)) {
        ok = false;
        break;
      }
      op |= choice << (2 * a);
      if (dom_.boundary[a] == Boundary::symmetric) mirror |= 1u << a;
    }
    if (!ok) continue;
    ghosts_.push_back(GhostSource{i, mirror});
    ghost_op_.push_back(op);
  }
}

template <int D>
int Neighbours<D>::build_ghosts(const Vec<D>* r, int n) {
  n_ = n;
  ghosts_.clear();
  ghost_op_.clear();
  for (int i = 0; i < n; ++i) add_ghosts_of(i, r[i]);
  const int ng = static_cast<int>(ghosts_.size());
  // Cell of each ghost: the source's cell coordinate, -1 / n across a low / high face.
  ghost_cell_.resize(ng);
  for (int g = 0; g < ng; ++g) {
    const int home = cell_[ghosts_[g].src];
    int c = 0, rest = home;
    for (int a = D - 1; a >= 0; --a) {
      const int k = rest / stride_[a] - 1;  // interior coordinate of the source
      rest %= stride_[a];
      unsigned choice = (ghost_op_[g] >> (2 * a)) & 3u;
      // A periodic image of a low-face particle lies beyond the high face, and vice versa.
      if (choice != 0 && dom_.boundary[a] == Boundary::periodic) choice ^= 3u;
      const int kk = choice == 1 ? -1 : choice == 2 ? n_cells_[a] : k;
      c += (kk + 1) * stride_[a];
    }
    ghost_cell_[g] = c;
  }
  // Cell ranges: counting sort of reals (already sorted) and of ghosts into their cells.
  int* cnt = count_.data();
  for (int c = 0; c <= cells_total_; ++c) cnt[c] = 0;
  for (int i = 0; i < n; ++i) ++cnt[cell_[i] + 1];
  for (int g = 0; g < ng; ++g) ++cnt[ghost_cell_[g] + 1];
  // Reals occupy interior cells and ghosts padding cells: two separate running offsets.
  int real_at = 0, ghost_at = n;
  for (int c = 0; c < cells_total_; ++c) {
    const int k = cnt[c + 1];
    const bool pad = padding_[c] != 0;
    int& at = pad ? ghost_at : real_at;
    range_[2 * c] = at;
    at += k;
    range_[2 * c + 1] = at;
  }
  // Ghosts in cell order (stable: source order within a cell).
  ghost_tmp_.resize(ng);
  ghost_op_tmp_.resize(ng);
  for (int c = 0; c < cells_total_; ++c) cnt[c] = range_[2 * c] - n;  // write cursors (ghosts)
  for (int g = 0; g < ng; ++g) {
    const int k = cnt[ghost_cell_[g]]++;
    ghost_tmp_[k] = ghosts_[g];
    ghost_op_tmp_[k] = ghost_op_[g];
  }
  ghosts_.swap(ghost_tmp_);
  ghost_op_.swap(ghost_op_tmp_);
  return ng;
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
