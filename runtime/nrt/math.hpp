#pragma once
/// The language's element-wise built-in functions on double, Vec<D> and Mat<D>.
///
/// Needs: tensor.hpp. Every function exists as nrt::NAME for double and applies component-wise to
/// Vec/Mat (two-argument ones take equal shapes, or a tensor and a scalar). Generated code always
/// calls the nrt:: spelling (never std::), so a scalar and a vector argument look the same.
/// Guarantees: NaN propagates through min/max/clamp/sign (so the NaN check still sees it);
/// mod(a, b) = a - floor(a / b) * b; sign(0) = 0; round is half away from zero.
#include <cmath>

#include "nrt/tensor.hpp"

namespace nrt {

/// f applied to every component.
template <int D, class F>
constexpr Vec<D> map(Vec<D> v, F f) {
  for (int k = 0; k < D; ++k) v.c[k] = f(v.c[k]);
  return v;
}
template <int D, class F>
constexpr Mat<D> map(Mat<D> a, F f) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] = f(a.m[r][c]);
  return a;
}
template <int D, class F>
constexpr Vec<D> zip(Vec<D> a, const Vec<D>& b, F f) {
  for (int k = 0; k < D; ++k) a.c[k] = f(a.c[k], b.c[k]);
  return a;
}
template <int D, class F>
constexpr Mat<D> zip(Mat<D> a, const Mat<D>& b, F f) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] = f(a.m[r][c], b.m[r][c]);
  return a;
}

// ---- scalar definitions ---------------------------------------------------------------------
inline double abs(double x) {
  return std::fabs(x);
}
inline double sqrt(double x) {
  return std::sqrt(x);
}
inline double cbrt(double x) {
  return std::cbrt(x);
}
inline double exp(double x) {
  return std::exp(x);
}
inline double log(double x) {
  return std::log(x);
}
inline double log10(double x) {
  return std::log10(x);
}
inline double sin(double x) {
  return std::sin(x);
}
inline double cos(double x) {
  return std::cos(x);
}
inline double tan(double x) {
  return std::tan(x);
}
inline double asin(double x) {
  return std::asin(x);
}
inline double acos(double x) {
  return std::acos(x);
}
inline double atan(double x) {
  return std::atan(x);
}
inline double sinh(double x) {
  return std::sinh(x);
}
inline double cosh(double x) {
  return std::cosh(x);
}
inline double tanh(double x) {
  return std::tanh(x);
}
inline double floor(double x) {
  return std::floor(x);
}
inline double ceil(double x) {
  return std::ceil(x);
}
inline double round(double x) {
  return std::round(x);
}
constexpr double sign(double x) {
  return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : x == 0.0 ? 0.0 : x;
}
inline double atan2(double y, double x) {
  return std::atan2(y, x);
}
inline double pow(double a, double b) {
  return std::pow(a, b);
}
constexpr double min(double a, double b) {
  return (a < b || a != a) ? a : b;
}
constexpr double max(double a, double b) {
  return (a > b || a != a) ? a : b;
}
constexpr double clamp(double x, double lo, double hi) {
  return min(max(x, lo), hi);
}
inline double mod(double a, double b) {
  return a - std::floor(a / b) * b;
}
/// x^n for a small integer n by repeated multiplication (what `x^2` compiles to).
constexpr double ipow(double x, int n) {
  if (n < 0) return 1.0 / ipow(x, -n);
  double r = 1.0;
  for (int k = 0; k < n; ++k) r *= x;
  return r;
}

// ---- element-wise on Vec and Mat ------------------------------------------------------------
#define NRT_ELEMENTWISE_1(name)                           \
  template <int D>                                        \
  inline Vec<D> name(const Vec<D>& v) {                   \
    return map(v, [](double x) { return nrt::name(x); }); \
  }                                                       \
  template <int D>                                        \
  inline Mat<D> name(const Mat<D>& a) {                   \
    return map(a, [](double x) { return nrt::name(x); }); \
  }
NRT_ELEMENTWISE_1(abs)
NRT_ELEMENTWISE_1(sqrt)
NRT_ELEMENTWISE_1(cbrt)
NRT_ELEMENTWISE_1(exp)
NRT_ELEMENTWISE_1(log)
NRT_ELEMENTWISE_1(log10)
NRT_ELEMENTWISE_1(sin)
NRT_ELEMENTWISE_1(cos)
NRT_ELEMENTWISE_1(tan)
NRT_ELEMENTWISE_1(asin)
NRT_ELEMENTWISE_1(acos)
NRT_ELEMENTWISE_1(atan)
NRT_ELEMENTWISE_1(sinh)
NRT_ELEMENTWISE_1(cosh)
NRT_ELEMENTWISE_1(tanh)
NRT_ELEMENTWISE_1(floor)
NRT_ELEMENTWISE_1(ceil)
NRT_ELEMENTWISE_1(round)
NRT_ELEMENTWISE_1(sign)
#undef NRT_ELEMENTWISE_1

#define NRT_ELEMENTWISE_2(name)                                           \
  template <int D>                                                        \
  inline Vec<D> name(const Vec<D>& a, const Vec<D>& b) {                  \
    return zip(a, b, [](double x, double y) { return nrt::name(x, y); }); \
  }                                                                       \
  template <int D>                                                        \
  inline Mat<D> name(const Mat<D>& a, const Mat<D>& b) {                  \
    return zip(a, b, [](double x, double y) { return nrt::name(x, y); }); \
  }                                                                       \
  template <int D>                                                        \
  inline Vec<D> name(const Vec<D>& a, double s) {                         \
    return map(a, [s](double x) { return nrt::name(x, s); });             \
  }                                                                       \
  template <int D>                                                        \
  inline Mat<D> name(const Mat<D>& a, double s) {                         \
    return map(a, [s](double x) { return nrt::name(x, s); });             \
  }                                                                       \
  template <int D>                                                        \
  inline Vec<D> name(double s, const Vec<D>& b) {                         \
    return map(b, [s](double y) { return nrt::name(s, y); });             \
  }                                                                       \
  template <int D>                                                        \
  inline Mat<D> name(double s, const Mat<D>& b) {                         \
    return map(b, [s](double y) { return nrt::name(s, y); });             \
  }
NRT_ELEMENTWISE_2(atan2)
NRT_ELEMENTWISE_2(pow)
NRT_ELEMENTWISE_2(min)
NRT_ELEMENTWISE_2(max)
NRT_ELEMENTWISE_2(mod)
#undef NRT_ELEMENTWISE_2

/// clamp on a tensor: lo and hi are tensors of the same shape or scalars.
template <int D, class L, class H>
inline Vec<D> clamp(const Vec<D>& x, const L& lo, const H& hi) {
  return min(max(x, lo), hi);
}
template <int D, class L, class H>
inline Mat<D> clamp(const Mat<D>& x, const L& lo, const H& hi) {
  return min(max(x, lo), hi);
}

}  // namespace nrt
