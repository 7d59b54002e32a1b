#pragma once
/// Finite-value checks on doubles, vectors and matrices: nrt::is_finite(x) and
/// nrt::first_nonfinite(a, n) (the lowest index i < n whose value has a NaN or Inf component).
///
/// Needs: tensor.hpp types or double. Guarantees: the answer does not depend on the thread
/// count (the minimum index is taken), and works without -ffinite-math-only assumptions
/// (a value x is finite iff x - x == 0).
#include "nrt/parallel.hpp"
#include "nrt/tensor.hpp"

namespace nrt {

constexpr bool is_finite(double x) {
  return x - x == 0.0;
}
template <int D>
constexpr bool is_finite(const Vec<D>& v) {
  double s = 0.0;
  for (int k = 0; k < D; ++k) s += v.c[k] - v.c[k];
  return s == 0.0;
}
template <int D>
constexpr bool is_finite(const Mat<D>& a) {
  double s = 0.0;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) s += a.m[r][c] - a.m[r][c];
  return s == 0.0;
}

/// The components of a value as a flat array of doubles (for messages and output).
inline const double* tensor_data(const double& x) {
  return &x;
}
template <int D>
const double* tensor_data(const Vec<D>& v) {
  return v.c;
}
template <int D>
const double* tensor_data(const Mat<D>& a) {
  return &a.m[0][0];
}
constexpr int tensor_size(const double&) {
  return 1;
}
template <int D>
constexpr int tensor_size(const Vec<D>&) {
  return D;
}
template <int D>
constexpr int tensor_size(const Mat<D>&) {
  return D * D;
}

/// The lowest index in [0, n) with a non-finite value, or -1.
template <class T>
int first_nonfinite(const T* a, int n) {
  int bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > parallel_min)
  for (int i = 0; i < n; ++i)
    if (!is_finite(a[i]) && i < bad) bad = i;
  return bad < n ? bad : -1;
}

}  // namespace nrt
