#pragma once
/// nrt::mpi::Decomposition<D>: recursive coordinate bisection of the domain's cell grid into one
/// box of whole cells per rank, with the cuts placed by particle count.
///
/// Needs: the same Domain on every rank; positions confined into the box (after `confine`).
/// Guarantees:
///   - the global grid is the serial one (nrt::Domain::cells, width L/n per axis) and a position's
///     cell is computed with the serial formula, so every rank agrees on the owner of a particle;
///   - every rank's box is a non-empty block of whole cells; the boxes tile the grid;
///   - `balance` (collective) cuts the rank range [r0, r1) into halves of (r1-r0)/2 and the rest
///     ranks, across the physically longest axis that can be cut (each side keeps at least as many
///     cells as ranks), at the cell plane whose particle count below it is closest to the share of
///     the lower half (the lowest such plane on ties; by cell count when there are no particles);
///     the result depends only on the set of positions, never on which rank holds them;
///   - memory is O(ranks) per rank (the cut tree and the boxes), never O(particles globally); a
///     cut costs one MPI_Allreduce of the histograms of one tree level (one bin per cell layer of
///     each box being cut);
///   - too many ranks for the grid (a box would be narrower than a cell) is a fatal error.
#include <cstdint>
#include <vector>

#include "nrt/domain.hpp"
#include "nrt/mpi/comm.hpp"

namespace nrt::mpi {

template <int D>
class Decomposition {
 public:
  struct Box {
    int lo[D] = {}, hi[D] = {};  ///< global cell coordinates, [lo, hi) per axis
    bool contains(const int* k) const {
      for (int a = 0; a < D; ++a)
        if (k[a] < lo[a] || k[a] >= hi[a]) return false;
      return true;
    }
  };

  /// Lays the grid over `dom` and cuts it by cell count (collective).
  void setup(const Comm& c, const Domain<D>& dom);
  /// Collective: re-cuts the grid by the particle count of r[0, n) on every rank.
  void balance(const Vec<D>* r, int n);

  /// Global cell coordinates of a confined position (the serial grid's formula).
  void cell_coords(const Vec<D>& x, int* k) const {
    for (int a = 0; a < D; ++a) {
      const double s = (x[a] - dom_.min[a]) * inv_width_[a];
      int q = 0;
      if (s >= n_cells_[a]) {
        q = n_cells_[a] - 1;
      } else if (s >= 0.0) {
        q = static_cast<int>(s);
      }
      k[a] = q;
    }
  }
  /// The rank owning global cell k (k inside the grid).
  int owner(const int* k) const;
  int owner_of(const Vec<D>& x) const {
    int k[D];
    cell_coords(x, k);
    return owner(k);
  }

  const Box& box(int rank) const { return boxes_[static_cast<std::size_t>(rank)]; }
  const Box& my_box() const { return box(comm_.rank); }
  const std::vector<Box>& boxes() const { return boxes_; }
  int cells(int a) const { return n_cells_[a]; }
  double width(int a) const { return width_[a]; }
  const Domain<D>& domain() const { return dom_; }
  const Comm& comm() const { return comm_; }
  /// Incremented by every cut (halo plans made for an older version are stale).
  std::int64_t version() const { return version_; }

 private:
  struct Node {
    int r0 = 0, r1 = 1;
    Box box{};
    int axis = -1, split = 0;
    int child[2] = {-1, -1};
  };
  int choose_axis(const Node& node) const;
  void cut(Node& node, const std::int64_t* hist, std::int64_t total);
  void run(const std::vector<int>& coords, int n);

  Comm comm_{};
  Domain<D> dom_{};
  int n_cells_[D] = {};
  double width_[D] = {}, inv_width_[D] = {};
  std::vector<Node> nodes_;
  std::vector<Box> boxes_;
  std::int64_t version_ = 0;
};

extern template class Decomposition<1>;
extern template class Decomposition<2>;
extern template class Decomposition<3>;

}  // namespace nrt::mpi
