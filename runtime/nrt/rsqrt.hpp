#pragma once
/// x^(q/4) for q = -2, -6, -10, ... (x^-0.5, x^-1.5, x^-2.5, ...) without a square root or a
/// division per value, for the lanes of generated all-pairs passes (nrt/pairs.hpp): the divider
/// (vsqrtpd + vdivpd) bounds the softened-gravity loop otherwise.
///
///   - rsqrt_start(x, y): y[l] ≈ 1/√x[l] for a block of pair_lanes values. With AVX-512 one
///     vrsqrt14pd (relative error < 2^-14); without it the IEEE 1/√x (so the refinement below
///     changes nothing but the last bit).
///   - rsqrt_pow(x, y0, q): x^(q/4) from a start y0 ≈ 1/√x (|y0 √x − 1| < 2^-12): with
///     e = 1 − x y0², x^-a = y0^(2a) (1 − e)^-a, the binomial series to e⁴ (Estrin), a = −q/4.
///     Max relative error (tests/runtime/rsqrt_test.cpp: 2·10⁴ arguments over 2^±300, starts
///     off by ±2^-14; tolerances 4e-16, 4.5e-16, 6e-16): 3.2e-16 for x^-0.5, 3.7e-16 for x^-1.5,
///     4.6e-16 for x^-2.5. From vrsqrt14pd starts over 2·10⁷ arguments: 3.3e-16 (x^-1.5) where
///     the IEEE 1/(x√x) has 2.7e-16, and 3.3e-16 (x^-0.5) where 1/√x has 1.7e-16.
///   Differences from the IEEE path: x = 0 gives NaN instead of +inf and x = +inf NaN instead
///   of 0 (both only where a pair's d² + ε² is 0 or infinite; the finite check reports the
///   first, the second is a non-finite position already); subnormal results lose precision.
/// Needs: nothing but <cmath>. Guarantees: the same value for the same (x, y0, q), whatever
/// the lane (the vector and the scalar code of the compiler round alike: no -ffast-math).
#include <cmath>
#include <limits>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace nrt {

inline constexpr int rsqrt_lanes = 8;  // = pair_lanes

/// y[l] ≈ 1/√x[l], l < rsqrt_lanes (see above).
__attribute__((always_inline)) inline void rsqrt_start(const double* x, double* y) {
#if defined(__AVX512F__)
  // the zero-masking form: the plain one's _mm512_undefined_pd trips GCC 12's -Wmaybe-uninitialized
  _mm512_storeu_pd(y, _mm512_maskz_rsqrt14_pd(0xFF, _mm512_loadu_pd(x)));
#else
  for (int l = 0; l < rsqrt_lanes; ++l) y[l] = 1.0 / std::sqrt(x[l]);
#endif
}

/// x^(q/4), q = -2 - 4k (k >= 0), from y0 ≈ 1/√x (see above).
__attribute__((always_inline)) inline double rsqrt_pow(double x, double y0, int q) {
  const double a = -0.25 * q;  // the exponent's magnitude, k + 1/2
  const double c1 = a, c2 = c1 * (a + 1) / 2, c3 = c2 * (a + 2) / 3, c4 = c3 * (a + 3) / 4;
  const double y2 = y0 * y0, e = std::fma(-x, y2, 1.0), e2 = e * e;
  const double p = std::fma(e2, std::fma(e2, c4, std::fma(e, c3, c2)), std::fma(e, c1, 1.0));
  double r = y0;
  for (int k = 0; k < (-q - 2) / 4; ++k) r *= y2;
  return r * p;
}

/// The smallest d2 whose square root is not below R (0 when R <= 0, NaN when R is NaN), so that
/// `d2 < sqrt_bound(R)` is exactly `std::sqrt(d2) < R` (std::sqrt is correctly rounded, hence
/// monotone): generated neighbour passes test a constant radius on d2 without a root per pair.
inline double sqrt_bound(double R) {
  if (!(R > 0.0)) return R == R ? 0.0 : R;
  const double inf = std::numeric_limits<double>::infinity();
  double t = R * R;  // within an ulp or two of the bound
  while (t < inf && std::sqrt(t) < R) t = std::nextafter(t, inf);
  while (t > 0.0 && std::sqrt(std::nextafter(t, 0.0)) >= R) t = std::nextafter(t, 0.0);
  return t;
}

}  // namespace nrt
