// nrt::mpi::Decomposition<D>: recursive coordinate bisection by particle count (D = 1, 2, 3).
#include "nrt/mpi/decomposition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace nrt::mpi {

template <int D>
void Decomposition<D>::setup(const Comm& c, const Domain<D>& dom) {
  comm_ = c;
  dom_ = dom;
  for (int a = 0; a < D; ++a) {
    n_cells_[a] = dom.cells(a);
    width_[a] = (dom.max[a] - dom.min[a]) / n_cells_[a];
    inv_width_[a] = 1.0 / width_[a];
  }
  run({}, 0);
}

template <int D>
void Decomposition<D>::balance(const Vec<D>* r, int n) {
  std::vector<int> coords(static_cast<std::size_t>(n) * D);
  for (int i = 0; i < n; ++i) cell_coords(r[i], &coords[static_cast<std::size_t>(i) * D]);
  run(coords, n);
}

template <int D>
int Decomposition<D>::choose_axis(const Node& node) const {
  int order[D];
  std::iota(order, order + D, 0);
  auto length = [&](int a) { return (node.box.hi[a] - node.box.lo[a]) * width_[a]; };
  std::stable_sort(order, order + D, [&](int a, int b) { return length(a) > length(b); });
  const std::int64_t r_lo = (node.r1 - node.r0) / 2, r_hi = node.r1 - node.r0 - r_lo;
  for (int a : order) {
    const int ext = node.box.hi[a] - node.box.lo[a];
    std::int64_t other = 1;
    for (int b = 0; b < D; ++b)
      if (b != a) other *= node.box.hi[b] - node.box.lo[b];
    const std::int64_t need_lo = (r_lo + other - 1) / other, need_hi = (r_hi + other - 1) / other;
    if (ext >= 2 && need_lo + need_hi <= ext) return a;
  }
  return -1;
}

template <int D>
void Decomposition<D>::cut(Node& node, const std::int64_t* hist, std::int64_t total) {
  const int a = node.axis, lo = node.box.lo[a], hi = node.box.hi[a];
  const std::int64_t ranks = node.r1 - node.r0, r_lo = ranks / 2, r_hi = ranks - r_lo;
  std::int64_t other = 1;
  for (int b = 0; b < D; ++b)
    if (b != a) other *= node.box.hi[b] - node.box.lo[b];
  const int k_min = lo + static_cast<int>((r_lo + other - 1) / other);
  const int k_max = hi - static_cast<int>((r_hi + other - 1) / other);
  // weight below plane k: particles (or cells when there are none); target: the lower share.
  const std::int64_t whole = total > 0 ? total : hi - lo;
  std::int64_t below = 0;
  for (int k = lo; k < k_min; ++k) below += total > 0 ? hist[k - lo] : 1;
  int best = k_min;
  std::int64_t best_err = -1;
  for (int k = k_min; k <= k_max; ++k) {
    const std::int64_t err = below * ranks - whole * r_lo;
    const std::int64_t abs_err = err < 0 ? -err : err;
    if (best_err < 0 || abs_err < best_err) {
      best = k;
      best_err = abs_err;
    }
    if (k < hi) below += total > 0 ? hist[k - lo] : 1;
  }
  node.split = best;
  Node low = node, high = node;
  low.r1 = node.r0 + static_cast<int>(r_lo);
  high.r0 = low.r1;
  low.box.hi[a] = best;
  high.box.lo[a] = best;
  low.axis = high.axis = -1;
  node.child[0] = static_cast<int>(nodes_.size());
  node.child[1] = node.child[0] + 1;
  const Node copy_low = low, copy_high = high;
  nodes_.push_back(copy_low);  // invalidates `node`: nothing is written through it afterwards
  nodes_.push_back(copy_high);
}

template <int D>
void Decomposition<D>::run(const std::vector<int>& coords, int n) {
  nodes_.assign(1, Node{});
  nodes_[0].r0 = 0;
  nodes_[0].r1 = comm_.size;
  for (int a = 0; a < D; ++a) nodes_[0].box.hi[a] = n_cells_[a];
  std::vector<int> frontier{0}, node_of(static_cast<std::size_t>(n), 0);
  while (!frontier.empty()) {
    std::vector<std::int64_t> offset(frontier.size(), -1);
    std::int64_t bins = 0;
    for (std::size_t f = 0; f < frontier.size(); ++f) {
      Node& node = nodes_[static_cast<std::size_t>(frontier[f])];
      if (node.r1 - node.r0 < 2) continue;
      node.axis = choose_axis(node);
      if (node.axis < 0)
        fatal(comm_, fmt::format("{} ranks are too many for the cell grid: ranks {}..{} share a "
                                 "block of cells that cannot be cut further",
                                 comm_.size, node.r0, node.r1 - 1));
      offset[f] = bins;
      bins += node.box.hi[node.axis] - node.box.lo[node.axis];
    }
    if (bins == 0) break;
    std::vector<std::int64_t> hist(static_cast<std::size_t>(bins), 0), sums(hist.size() + 1, 0);
    std::vector<int> slot_of(nodes_.size(), -1);
    for (std::size_t f = 0; f < frontier.size(); ++f) slot_of[frontier[f]] = static_cast<int>(f);
    for (int i = 0; i < n; ++i) {
      const int f = slot_of[node_of[i]];
      const Node& node = nodes_[node_of[i]];
      if (f < 0 || offset[f] < 0) continue;
      const int k = coords[static_cast<std::size_t>(i) * D + node.axis];
      ++hist[offset[f] + k - node.box.lo[node.axis]];
    }
    hist.push_back(n);  // the last bin: the particle count (only its sum is used: 0 or not)
    MPI_Allreduce(hist.data(), sums.data(), static_cast<int>(hist.size()), MPI_INT64_T, MPI_SUM,
                  comm_.comm);
    std::vector<int> next;
    for (std::size_t f = 0; f < frontier.size(); ++f) {
      if (offset[f] < 0) continue;
      const int id = frontier[f];
      const Node& node = nodes_[id];
      const int ext = node.box.hi[node.axis] - node.box.lo[node.axis];
      const std::int64_t* h = sums.data() + offset[f];
      const std::int64_t total = std::accumulate(h, h + ext, std::int64_t{0});
      cut(nodes_[id], h, total);
      next.push_back(nodes_[id].child[0]);
      next.push_back(nodes_[id].child[1]);
    }
    for (int i = 0; i < n; ++i) {
      const Node& node = nodes_[node_of[i]];
      if (node.child[0] < 0) continue;
      const int k = coords[static_cast<std::size_t>(i) * D + node.axis];
      node_of[i] = node.child[k < node.split ? 0 : 1];
    }
    frontier.swap(next);
  }
  boxes_.assign(static_cast<std::size_t>(comm_.size), Box{});
  for (const Node& node : nodes_)
    if (node.child[0] < 0) boxes_[static_cast<std::size_t>(node.r0)] = node.box;
  ++version_;
}

template <int D>
int Decomposition<D>::owner(const int* k) const {
  int at = 0;
  while (nodes_[at].child[0] >= 0) {
    const Node& node = nodes_[at];
    at = node.child[k[node.axis] < node.split ? 0 : 1];
  }
  return nodes_[at].r0;
}

template class Decomposition<1>;
template class Decomposition<2>;
template class Decomposition<3>;

}  // namespace nrt::mpi
