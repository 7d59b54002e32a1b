// Kernel normalisation (numerical quadrature in 1/2/3-D) and derivatives (finite differences).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "nrt/kernels.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

/// Integral of W over its support in Dim dimensions: the radial integral of W(d) * area(d) on
/// [0, R] by composite Gauss-Legendre (5 points on each of many panels, panels split at the
/// kernels' knots so every piece is smooth).
template <class K, int Dim>
double integral(double R) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
  const int panels = 3000;  // a multiple of 2 and 3: knots at R/2 (q=1) and R/3, 2R/3 (quintic)
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = R * p / panels, b = R * (p + 1) / panels;
    for (int k = 0; k < 5; ++k) {
      const double d = 0.5 * (a + b) + 0.5 * (b - a) * x[k];
      const double area = Dim == 1 ? 2.0 : Dim == 2 ? 2.0 * pi * d : 4.0 * pi * d * d;
      sum += 0.5 * (b - a) * w[k] * K::w(d, R) * area;
    }
  }
  return sum;
}

/// dw_over_d(d) * d = dw(d) to rounding (4e-15 relative) inside the support, 0 beyond it, and
/// at d = 0 the limit of dw/d (within 1e-6 of its value at d = 1e-7 R) where it is finite.
template <template <int> class K>
void check_over_d(const char* name) {
  for (double R : {1.0, 0.37})
    for (double q : {1e-3, 0.05, 0.2, 0.31, 0.45, 0.5, 0.58, 0.72, 0.9, 0.999}) {
      const double d = q * R;
      const double a = K<2>::dw_over_d(d, R) * d, b = K<2>::dw(d, R);
      EXPECT_NEAR(a, b, 4e-15 * std::abs(b)) << name << " 2-D, d = " << d << ", R = " << R;
      EXPECT_NEAR(K<3>::dw_over_d(d, R) * d, K<3>::dw(d, R), 4e-15 * std::abs(K<3>::dw(d, R)))
          << name << " 3-D";
      EXPECT_NEAR(K<1>::dw_over_d(d, R) * d, K<1>::dw(d, R), 4e-15 * std::abs(K<1>::dw(d, R)))
          << name << " 1-D";
    }
  EXPECT_EQ(K<2>::dw_over_d(1.0, 1.0), 0.0) << name;
  EXPECT_EQ(K<2>::dw_over_d(1.5, 1.0), 0.0) << name;
  const double at0 = K<3>::dw_over_d(0.0, 0.8), near0 = K<3>::dw_over_d(0.8e-7, 0.8);
  EXPECT_TRUE(std::isfinite(at0)) << name;
  const std::string n = name;
  if (n == "quadratic" || n == "cone") {
    EXPECT_EQ(at0, 0.0) << name << ": dW/dd does not vanish at 0; the limit is infinite";
  } else if (n != "tophat") {
    EXPECT_LT(at0, 0.0) << name;
    EXPECT_NEAR(at0, near0, 1e-6 * std::abs(near0)) << name << ": the limit at d = 0";
  }
}

template <template <int> class K>
void check_family(const char* name) {
  for (double R : {1.0, 0.37}) {
    EXPECT_NEAR((integral<K<1>, 1>(R)), 1.0, 1e-6) << name << " 1-D, R = " << R;
    EXPECT_NEAR((integral<K<2>, 2>(R)), 1.0, 1e-6) << name << " 2-D, R = " << R;
    EXPECT_NEAR((integral<K<3>, 3>(R)), 1.0, 1e-6) << name << " 3-D, R = " << R;
  }
  // Zero at and beyond the support, positive inside.
  EXPECT_EQ(K<3>::w(1.0, 1.0), 0.0) << name;
  EXPECT_EQ(K<2>::w(1.5, 1.0), 0.0) << name;
  EXPECT_EQ(K<2>::dw(1.5, 1.0), 0.0) << name;
  EXPECT_GT(K<2>::w(0.3, 1.0), 0.0) << name;
  // dw against a central difference away from the knots.
  for (double d : {0.05, 0.2, 0.31, 0.45, 0.58, 0.72, 0.9}) {
    const double R = 1.0, h = 1e-6;
    const double fd = (K<3>::w(d + h, R) - K<3>::w(d - h, R)) / (2 * h);
    EXPECT_NEAR(K<3>::dw(d, R), fd, 1e-6 * (1.0 + std::abs(fd))) << name << " d = " << d;
    const double fd1 = (K<1>::w(d * 0.5 + h, 0.5) - K<1>::w(d * 0.5 - h, 0.5)) / (2 * h);
    EXPECT_NEAR(K<1>::dw(d * 0.5, 0.5), fd1, 1e-6 * (1.0 + std::abs(fd1))) << name;
  }
  check_over_d<K>(name);
}

TEST(Kernels, Quadratic) {
  check_family<nrt::kernels::quadratic>("quadratic");
}
TEST(Kernels, Cubic) {
  check_family<nrt::kernels::cubic>("cubic");
}
TEST(Kernels, WendlandC2) {
  check_family<nrt::kernels::wendland_c2>("wendland_c2");
}
TEST(Kernels, WendlandC4) {
  check_family<nrt::kernels::wendland_c4>("wendland_c4");
}
TEST(Kernels, Quintic) {
  check_family<nrt::kernels::quintic>("quintic");
}
TEST(Kernels, Gaussian) {
  check_family<nrt::kernels::gaussian>("gaussian");
}
TEST(Kernels, Tophat) {
  check_family<nrt::kernels::tophat>("tophat");
}
TEST(Kernels, Cone) {
  check_family<nrt::kernels::cone>("cone");
}

TEST(Kernels, KnownValues) {
  // Cubic spline at d = 0 in 3-D: 1/(pi h^3) with h = R/2.
  EXPECT_DOUBLE_EQ(nrt::kernels::cubic<3>::w(0.0, 2.0), 1.0 / pi);
  // Smooth kernels have zero slope at the centre and are continuous at q = 1.
  EXPECT_EQ(nrt::kernels::wendland_c2<2>::dw(0.0, 1.0), 0.0);
  EXPECT_NEAR(nrt::kernels::cubic<2>::w(0.5 - 1e-12, 1.0), nrt::kernels::cubic<2>::w(0.5, 1.0),
              1e-9);
  // Gaussian: C exp(-q^2) with the truncation-normalised constant.
  EXPECT_NEAR(nrt::kernels::gaussian<1>::w(0.5, 2.0), 0.56684111606506973695 * std::exp(-0.25),
              1e-15);
}

}  // namespace

namespace {
/// Distance in units in the last place between two finite doubles of the same sign.
long long ulps(double a, double b) {
  long long x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x > y ? x - y : y - x;
}
}  // namespace

TEST(QuarterPower, MatchesPowWithinTwoUlps) {
  for (int q = -9; q <= 13; ++q)
    for (double x : {1e-12, 3.7e-5, 0.004, 0.5, 1.0, 1.7, 42.0, 1e7}) {
      const double want = std::pow(x, q / 4.0);
      EXPECT_LE(ulps(nrt::qpow(x, q), want), 2) << "x = " << x << ", q = " << q;
    }
}

TEST(QuarterPower, EdgeValues) {
  EXPECT_EQ(nrt::qpow(0.0, 6), 0.0);  // a Hertz overlap of zero
  EXPECT_EQ(nrt::qpow(0.0, 1), 0.0);
  EXPECT_EQ(nrt::qpow(2.0, 0), 1.0);
  EXPECT_EQ(nrt::qpow(3.0, 8), 9.0);
  EXPECT_TRUE(std::isnan(nrt::qpow(-1.0, 6)));
  EXPECT_TRUE(std::isinf(nrt::qpow(0.0, -2)));
}
