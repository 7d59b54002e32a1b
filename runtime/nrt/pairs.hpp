#pragma once
/// What generated all-pairs passes (`within all`) use to vectorise their inner loop without
/// making the result depend on anything but i and n:
///   - nrt::Lanes<T>: L partial sums of a pair sum, one per lane; a pair j adds into lane
///     (j - first) mod L of its half (see for_each_other), and total() combines the lanes in a
///     fixed tree order. The summation order is therefore a function of (i, n) only: the same
///     on any thread count, on any run, at any array alignment (unlike `omp simd reduction`,
///     whose peeling for alignment would make it depend on addresses).
///   - nrt::SoaPositions<D>: the positions copied to one array per axis (unit-stride loads).
///   - nrt::for_each_other(i, n, pair): calls pair(j, lane) for every j != i in [0, n): j < i,
///     then j > i, each half in blocks of L consecutive j (lane = offset in the block, the
///     block loop under `omp simd`), its remainder into lanes 0, 1, ...
/// Needs: a pair callable that only reads shared data and adds into Lanes at its lane.
#include <vector>

#include "nrt/check.hpp"
#include "nrt/tensor.hpp"

namespace nrt {

inline constexpr int pair_lanes = 8;  // lane_total is written for 8

__attribute__((always_inline)) inline double component(double x, int) {
  return x;
}
template <int D>
inline double component(const Vec<D>& v, int k) {
  return v[k];
}
template <int D>
inline double component(const Mat<D>& m, int k) {
  return m.m[k / D][k % D];
}

/// The lane array of a pair sum of type T: components x lanes doubles.
template <class T>
using Lanes = double[tensor_size(T{})][pair_lanes];

template <class T, int C, int L>
__attribute__((always_inline)) inline void lane_add(double (&acc)[C][L], int lane, const T& t) {
  for (int k = 0; k < C; ++k) acc[k][lane] += component(t, k);
}

/// The lanes summed pairwise: ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)). Written with constant
/// indices only, so that the compiler keeps the lanes in registers through the pair loop.
template <class T, int C>
inline T lane_total(const double (&acc)[C][8]) {
  T out{};
  auto* o = const_cast<double*>(tensor_data(out));
  for (int k = 0; k < C; ++k) {
    const double* a = acc[k];
    o[k] = ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
  return out;
}

template <int D>
class SoaPositions {
 public:
  SoaPositions(const Vec<D>* r, int n) {
    for (int a = 0; a < D; ++a) {
      x_[a].resize(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) x_[a][k] = r[k][a];
      p_[a] = x_[a].data();
    }
  }
  const double* at_ptr(int a) const { return p_[a]; }
  Vec<D> at(int j) const {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = p_[a][j];
    return v;
  }

 private:
  std::vector<double> x_[D];
  const double* p_[D] = {};
};

template <class F, int L = pair_lanes>
inline void for_each_other(int i, int n, F&& pair) {
  for (int half = 0; half < 2; ++half) {
    const int begin = half ? i + 1 : 0, end = half ? n : i;
    int j0 = begin;
    for (; j0 + L <= end; j0 += L) {
#pragma omp simd
      for (int l = 0; l < L; ++l) pair(j0 + l, l);
    }
    for (int l = 0; j0 + l < end; ++l) pair(j0 + l, l);
  }
}

}  // namespace nrt
