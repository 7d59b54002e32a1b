#pragma once
/// nrt::Domain<D>: the box, its per-axis boundaries and the cell grid laid over it.
///
/// Needs: min < max per axis and cell > 0 (the largest interaction radius, per axis).
/// Guarantees: the grid has n[a] = max(1, floor(L/cell + 1e-9)) cells per axis of width
/// w[a] = L[a]/n[a] >= cell[a] (L = max - min), so every pair closer than the radius lies in the
/// 3^D stencil; `confine` applies the boundary to one position (wrap / reflect / mark removed).
#include <cmath>
#include <cstdint>

#include "nrt/tensor.hpp"

namespace nrt {

enum class Boundary : std::uint8_t { periodic, symmetric, cutoff };

template <int D>
struct Domain {
  Vec<D> min{}, max{};
  Vec<D> cell{};  ///< the cell size = the largest interaction radius (per axis)
  Boundary boundary[D] = {};

  Vec<D> length() const { return max - min; }
  /// Cells per axis (without the padding layer).
  int cells(int a) const {
    const double k = std::floor((max[a] - min[a]) / cell[a] + 1e-9);
    return k < 1.0 ? 1 : static_cast<int>(k);
  }
};

/// What `confine` did to a position.
enum class Confined : std::uint8_t { inside, moved, removed };

/// Applies the boundaries to one position: periodic axes wrap into [min, max) (x -= floor(s) * L
/// with s = (x - min)/L; a result that rounds to max maps to min), symmetric axes reflect a
/// position that left back inside (2*max - x or 2*min - x, clamped to the box if it is still
/// outside after one reflection), cutoff axes report `removed` when x < min or x >= max.
template <int D>
inline Confined confine(const Domain<D>& dom, Vec<D>& x) {
  Confined what = Confined::inside;
  for (int a = 0; a < D; ++a) {
    const double lo = dom.min[a], hi = dom.max[a];
    double v = x[a];
    if (v >= lo && v < hi) continue;
    if (!(v == v)) return Confined::removed;  // NaN: never kept (the NaN check fires first)
    switch (dom.boundary[a]) {
      case Boundary::periodic: {
        const double len = hi - lo;
        v -= std::floor((v - lo) / len) * len;
        if (v >= hi || v < lo) v = lo;
        break;
      }
      case Boundary::symmetric:
        v = v < lo ? 2.0 * lo - v : 2.0 * hi - v;
        if (v < lo) v = lo;
        if (v > hi) v = hi;
        break;
      case Boundary::cutoff:
        return Confined::removed;
    }
    x[a] = v;
    what = Confined::moved;
  }
  return what;
}

}  // namespace nrt
