#pragma once
/// Linear algebra that Eigen does better than hand-written code: eigvals(A), the eigenvalues of
/// a symmetric matrix. (det() and inverse() of the fixed 1x1..3x3 matrices stay closed-form in
/// tensor.hpp: Eigen's fixed-size versions use the same cofactor formulas.)
///
/// Needs: Eigen 3.4 (`-isystem /usr/include/eigen3`; the runtime's CMake target links
/// Eigen3::Eigen). Only a case that calls eigvals() includes this header (nautc adds the
/// #include), so other cases do not pay for Eigen's compile time.
/// Guarantees: eigvals(A) are the eigenvalues of the symmetric part (A + A^T)/2 in ascending
/// order, from Eigen's iterative self-adjoint solver (accurate to a few ulps; deterministic, no
/// allocation).
#include <Eigen/Eigenvalues>

#include "nrt/tensor.hpp"

namespace nrt {

template <int D>
inline Vec<D> eigvals(const Mat<D>& a) {
  using M = Eigen::Matrix<double, D, D>;
  M m;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) m(r, c) = 0.5 * (a.m[r][c] + a.m[c][r]);
  const Eigen::SelfAdjointEigenSolver<M> solver(m, Eigen::EigenvaluesOnly);
  Vec<D> out{};
  for (int k = 0; k < D; ++k) out.c[k] = solver.eigenvalues()(k);
  return out;
}

}  // namespace nrt
