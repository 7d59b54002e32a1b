#pragma once
/// SPH kernels: nrt::kernels::FAMILY<Dim>::w(d, R), ::dw(d, R) = dW/dd and
/// ::dw_over_d(d, R) = (dW/dd) / d, so that the gradient -dw(d) r_ij/d is -dw_over_d(d) r_ij.
///
/// Needs: d >= 0 (a distance) and R > 0 (the support radius). h = R/2 and q = d/h in [0, 2]
/// (the original's convention); W = C_Dim / h^Dim * f(q) and W = dW = 0 for d >= R.
/// Guarantees: every kernel integrates to 1 over its support in its dimension (tested to 1e-6 in
/// 1-D, 2-D and 3-D); dw is the exact derivative of w (tested against finite differences).
/// Each form multiplies by ih = 1/h = 2/R instead of dividing by h: for a constant R (a `const`
/// radius) the compiler folds ih, so W and dW cost no division per pair.
/// The families (f(q), constants C_1 / C_2 / C_3):
///   quadratic    3/16 q^2 - 3/4 q + 3/4                       1, 2/pi, 5/(4 pi)
///   cubic        1 - 3/2 q^2 + 3/4 q^3 (q<1), (2-q)^3/4        2/3, 10/(7 pi), 1/pi
///   wendland_c2  (1 - q/2)^4 (2q + 1)                          3/4, 7/(4 pi), 21/(16 pi)
///   wendland_c4  (1 - q/2)^6 (35/12 q^2 + 3q + 1)              27/32, 9/(4 pi), 495/(256 pi)
///   quintic      Morris' quintic spline on s = 3q/2 in [0,3]:  1/80, 63/(1912 pi), 9/(320 pi)
///                (3-s)^5 - 6(2-s)^5 [s<2] + 15(1-s)^5 [s<1]
///   gaussian     exp(-q^2), truncated at q = 2 and normalised for the truncation:
///                1/(sqrt(pi) erf 2), 1/(pi (1 - e^-4)), 1/(pi (sqrt(pi) erf 2 - 4 e^-4));
///                (W jumps from C e^-4 ~ 0.018 C to 0 at d = R; the original's X form was not
///                normalised and HEAD's had a wrong 1-D constant and a derivative missing a 2)
///   tophat       1 (d < R); constants in R: 1/(2R), 1/(pi R^2), 3/(4 pi R^3); dw = 0
///   cone         1 - d/R; constants in R: 1/R, 3/(pi R^2), 3/(pi R^3)
#include <cmath>

namespace nrt::kernels {

namespace detail {
inline constexpr double pi = 3.14159265358979323846;
/// i^Dim (i = 1/h: the kernels' normalisation).
template <int Dim>
constexpr double pow_of(double i) {
  static_assert(Dim >= 1 && Dim <= 3, "kernels exist for 1, 2 and 3 dimensions");
  if constexpr (Dim == 1) return i;
  if constexpr (Dim == 2) return i * i;
  if constexpr (Dim == 3) return i * i * i;
}
/// 1 / x^Dim.
template <int Dim>
constexpr double inv_pow(double x) {
  return pow_of<Dim>(1.0 / x);
}
template <int Dim>
constexpr double pick(double c1, double c2, double c3) {
  return Dim == 1 ? c1 : Dim == 2 ? c2 : c3;
}
}  // namespace detail

template <int Dim>
struct quadratic {
  static constexpr double c = detail::pick<Dim>(1.0, 2.0 / detail::pi, 5.0 / (4.0 * detail::pi));
  static double w(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    return c * detail::pow_of<Dim>(ih) * (0.1875 * q * q - 0.75 * q + 0.75);
  }
  static double dw(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    return c * detail::pow_of<Dim>(ih) * ih * (0.375 * q - 0.75);
  }
  static double dw_over_d(double d, double R) { return d > 0.0 ? dw(d, R) / d : 0.0; }
};

template <int Dim>
struct cubic {
  static constexpr double c =
      detail::pick<Dim>(2.0 / 3.0, 10.0 / (7.0 * detail::pi), 1.0 / detail::pi);
  static double w(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double f =
        q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return c * detail::pow_of<Dim>(ih) * f;
  }
  static double dw(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double f = q < 1.0 ? -3.0 * q + 2.25 * q * q : -0.75 * (2.0 - q) * (2.0 - q);
    return c * detail::pow_of<Dim>(ih) * ih * f;
  }
  static double dw_over_d(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return c * detail::pow_of<Dim>(ih) * ih * ih * (-3.0 + 2.25 * q);
    return c * detail::pow_of<Dim>(ih) * ih * (-0.75 * (2.0 - q) * (2.0 - q)) / d;
  }
};

template <int Dim>
struct wendland_c2 {
  static constexpr double c =
      detail::pick<Dim>(0.75, 7.0 / (4.0 * detail::pi), 21.0 / (16.0 * detail::pi));
  static double w(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q, u2 = u * u;
    return c * detail::pow_of<Dim>(ih) * u2 * u2 * (2.0 * q + 1.0);
  }
  static double dw(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q;
    return c * detail::pow_of<Dim>(ih) * ih * (-5.0 * q * u * u * u);
  }
  static double dw_over_d(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q;
    return c * detail::pow_of<Dim>(ih) * ih * ih * (-5.0 * u * u * u);
  }
};

template <int Dim>
struct wendland_c4 {
  static constexpr double c =
      detail::pick<Dim>(27.0 / 32.0, 9.0 / (4.0 * detail::pi), 495.0 / (256.0 * detail::pi));
  static double w(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q, u3 = u * u * u;
    return c * detail::pow_of<Dim>(ih) * u3 * u3 * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
  }
  static double dw(double d, double R) {
    // d/dq [u^6 p(q)] = u^5 (u p' - 3 p) = -(14/3) q (1 + 5q/2) u^5, u = 1 - q/2
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q, u5 = u * u * u * u * u;
    return c * detail::pow_of<Dim>(ih) * ih * (-14.0 / 3.0 * q * (1.0 + 2.5 * q) * u5);
  }
  static double dw_over_d(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q, u5 = u * u * u * u * u;
    return c * detail::pow_of<Dim>(ih) * ih * ih * (-14.0 / 3.0 * (1.0 + 2.5 * q) * u5);
  }
};

template <int Dim>
struct quintic {
  static constexpr double c =
      detail::pick<Dim>(1.0 / 80.0, 63.0 / (1912.0 * detail::pi), 9.0 / (320.0 * detail::pi));
  static double w(double d, double R) {
    const double ih = 2.0 / R, s = 1.5 * d * ih;
    if (s >= 3.0) return 0.0;
    auto p5 = [](double x) { return x * x * x * x * x; };
    double f = p5(3.0 - s);
    if (s < 2.0) f -= 6.0 * p5(2.0 - s);
    if (s < 1.0) f += 15.0 * p5(1.0 - s);
    return c * detail::pow_of<Dim>(ih) * f;
  }
  static double dw(double d, double R) {
    const double ih = 2.0 / R, s = 1.5 * d * ih;
    if (s >= 3.0) return 0.0;
    auto p4 = [](double x) { return x * x * x * x; };
    double f = -5.0 * p4(3.0 - s);
    if (s < 2.0) f += 30.0 * p4(2.0 - s);
    if (s < 1.0) f -= 75.0 * p4(1.0 - s);
    return c * detail::pow_of<Dim>(ih) * ih * (f * 1.5);
  }
  /// At d = 0 the limit 1.5² f''(0) = -270 (in units of c ih^Dim ih²).
  static double dw_over_d(double d, double R) {
    if (d > 0.0) return dw(d, R) / d;
    const double ih = 2.0 / R;
    return c * detail::pow_of<Dim>(ih) * ih * ih * -270.0;
  }
};

template <int Dim>
struct gaussian {
  // 1/(sqrt(pi) erf 2), 1/(pi (1 - e^-4)), 1/(pi (sqrt(pi) erf 2 - 4 e^-4))
  static constexpr double c =
      detail::pick<Dim>(0.56684111606506973695, 0.32424870843767355606, 0.18824876908464953375);
  static double w(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    return c * detail::pow_of<Dim>(ih) * std::exp(-q * q);
  }
  static double dw(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    return c * detail::pow_of<Dim>(ih) * ih * (-2.0 * q * std::exp(-q * q));
  }
  static double dw_over_d(double d, double R) {
    const double ih = 2.0 / R, q = d * ih;
    if (q >= 2.0) return 0.0;
    return c * detail::pow_of<Dim>(ih) * ih * ih * (-2.0 * std::exp(-q * q));
  }
};

template <int Dim>
struct tophat {
  static constexpr double c = detail::pick<Dim>(0.5, 1.0 / detail::pi, 3.0 / (4.0 * detail::pi));
  static double w(double d, double R) { return d < R ? c * detail::inv_pow<Dim>(R) : 0.0; }
  static double dw(double, double) { return 0.0; }
  static double dw_over_d(double, double) { return 0.0; }
};

template <int Dim>
struct cone {
  static constexpr double c = detail::pick<Dim>(1.0, 3.0 / detail::pi, 3.0 / detail::pi);
  static double w(double d, double R) {
    return d < R ? c * detail::inv_pow<Dim>(R) * (1.0 - d / R) : 0.0;
  }
  static double dw(double d, double R) { return d < R ? -c * detail::inv_pow<Dim>(R) / R : 0.0; }
  static double dw_over_d(double d, double R) { return d > 0.0 ? dw(d, R) / d : 0.0; }
};

}  // namespace nrt::kernels

namespace nrt {

/// x^(q/4) for a constant integer q, |q| <= 64: what `x^1.5`, `x^0.25`, `x^2.5` compile to (the
/// Hertz law's δ^(3/2) and δ^(1/4)). One or two square roots and a few products instead of a
/// pow call (about 10x faster); within 2 ulp of std::pow; NaN for x < 0 (as pow), 0 at x = 0
/// for q > 0.
inline double qpow(double x, int q) {
  if (q < 0) return 1.0 / qpow(x, -q);
  double r = 1.0;
  for (int k = 0; k < q / 4; ++k) r *= x;
  switch (q % 4) {
    case 1:
      return r * std::sqrt(std::sqrt(x));
    case 2:
      return r * std::sqrt(x);
    case 3: {
      const double s = std::sqrt(x);
      return r * (s * std::sqrt(s));
    }
    default:
      return r;
  }
}

}  // namespace nrt
