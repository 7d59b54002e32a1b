// x^-(k+½) in the lanes of all-pairs passes (nrt/rsqrt.hpp, nrt::for_each_other with a Q):
// accuracy against long double, from the worst start the hardware may give, and the same value
// for the same argument in every lane and block. Compiled with -march=native (CMakeLists), so
// on an AVX-512 machine rsqrt_start is vrsqrt14pd; elsewhere its IEEE fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>
#include <vector>

#include "nrt/pairs.hpp"
#include "nrt/rsqrt.hpp"

namespace {

long double exact(double x, int q) {
  return std::pow(static_cast<long double>(x), static_cast<long double>(q) / 4);
}

double rel_error(double v, double x, int q) {
  const long double ref = exact(x, q);
  return static_cast<double>(std::fabs(static_cast<long double>(v) / ref - 1));
}

/// Arguments spread over 2^-300 .. 2^300 (exponent uniform) plus the range of d² + ε².
std::vector<double> arguments(int count) {
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> e(-300.0, 300.0), u(1e-4, 1e4);
  std::vector<double> x;
  for (int k = 0; k < count; ++k) x.push_back(k % 2 ? std::exp2(e(g)) : u(g));
  return x;
}

// The tolerances (max relative error) documented in nrt/rsqrt.hpp and runtime/API.md.
double tolerance(int q) {
  return q == -2 ? 4e-16 : q == -6 ? 4.5e-16 : 6e-16;
}

TEST(Rsqrt, PowFromAStartOff2ToMinus14IsWithinAFewUlp) {
  const std::vector<double> xs = arguments(20000);
  for (const int q : {-2, -6, -10}) {
    double worst = 0;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const double x = xs[k];
      // the worst starts vrsqrt14pd may return: 1/√x (1 ± 2^-14), and one in between
      const double y = 1.0 / std::sqrt(x), d = std::ldexp(1.0, -14);
      for (const double f : {1.0 + d, 1.0 - d, 1.0 + d * ((k % 7) / 3.5 - 1.0)})
        worst = std::fmax(worst, rel_error(nrt::rsqrt_pow(x, y * f, q), x, q));
    }
    std::printf("[measured] x^(%d/4) from starts off by 2^-14: max rel. error %.3g\n", q, worst);
    EXPECT_LE(worst, tolerance(q)) << "q " << q;
    EXPECT_GT(worst, 0.0);  // it is not the long double value: the test can see an error
  }
}

TEST(Rsqrt, StartsAreWithin2ToMinus14AndThePowsWithinTolerance) {
  const std::vector<double> xs = arguments(20000);
  double worst_start = 0, worst6 = 0, worst2 = 0;
  for (std::size_t k = 0; k + nrt::rsqrt_lanes <= xs.size(); k += nrt::rsqrt_lanes) {
    double y[nrt::rsqrt_lanes];
    nrt::rsqrt_start(&xs[k], y);
    for (int l = 0; l < nrt::rsqrt_lanes; ++l) {
      const double x = xs[k + l];
      worst_start = std::fmax(worst_start, rel_error(y[l], x, -2));
      worst6 = std::fmax(worst6, rel_error(nrt::rsqrt_pow(x, y[l], -6), x, -6));
      worst2 = std::fmax(worst2, rel_error(nrt::rsqrt_pow(x, y[l], -2), x, -2));
    }
  }
  std::printf("[measured] rsqrt_start %.3g, x^-1.5 %.3g, x^-0.5 %.3g (max rel. errors)\n",
              worst_start, worst6, worst2);
  EXPECT_LE(worst_start, std::ldexp(1.0, -14));
  EXPECT_LE(worst6, tolerance(-6));
  EXPECT_LE(worst2, tolerance(-2));
}

TEST(Rsqrt, NegativeAndNanArgumentsGiveNan) {
  for (const double x : {-1.0, -1e-300, std::nan("")}) {
    double in[nrt::rsqrt_lanes], y[nrt::rsqrt_lanes];
    for (double& v : in) v = x;
    nrt::rsqrt_start(in, y);
    EXPECT_TRUE(std::isnan(nrt::rsqrt_pow(x, y[0], -6))) << x;
  }
}

/// Σ_{j≠i} x_j^-1.5 through for_each_other's Q, and each term as seen by the pair.
struct Terms {
  std::vector<double> value;  // value[j]: Q.qpow(x_j, -6) on the adding call
  std::vector<int> adds;
};

Terms run(int i, const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  Terms t{std::vector<double>(n, 0.0), std::vector<int>(n, 0)};
  alignas(64) nrt::Lanes<double> acc = {};
  nrt::for_each_other(i, n, [&](const int j, const int, auto& Q) {
    const double v = 2.0 * Q.qpow(x[j], -6);
    if constexpr (std::is_same_v<std::decay_t<decltype(Q)>, nrt::LaneUse>) {
      t.value[j] = v;
      ++t.adds[j];
    }
    Q.add(acc, v);
  });
  return t;
}

TEST(Rsqrt, LanesGiveEachArgumentTheSameValueInAnyBlock) {
  std::vector<double> x = arguments(37);
  x[5] = x[34];  // i = 0: j = 5 in the full block 1..8, j = 34 in the remainder 33..36
  for (const int i : {0, 3, 20, 36}) {
    const Terms t = run(i, x);
    for (int j = 0; j < 37; ++j) {
      EXPECT_EQ(t.adds[j], j == i ? 0 : 1) << "i " << i << " j " << j;
      if (j == i) continue;
      double in[nrt::rsqrt_lanes] = {x[j], 1, 1, 1, 1, 1, 1, 1}, y[nrt::rsqrt_lanes];
      nrt::rsqrt_start(in, y);
      EXPECT_EQ(t.value[j], 2.0 * nrt::rsqrt_pow(x[j], y[0], -6)) << "i " << i << " j " << j;
      EXPECT_LE(rel_error(t.value[j] / 2.0, x[j], -6), tolerance(-6));
    }
  }
  const Terms t0 = run(0, x);
  EXPECT_EQ(t0.value[5], t0.value[34]);
}

TEST(Rsqrt, OtherExponentsAndLaterCallsUseQpow) {
  // q = -4 is no half power; a fifth half-power call has no slot: both are nrt::qpow.
  std::vector<double> x = {2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0, 29.0};
  std::vector<double> got(x.size());
  nrt::for_each_other(0, static_cast<int>(x.size()), [&](const int j, const int, auto& Q) {
    double v = Q.qpow(x[j], -4);
    for (int k = 0; k < nrt::RsqrtBlock::slots; ++k) v += 0.0 * Q.qpow(x[j], -2);
    v += Q.qpow(x[j], -6);  // the fifth call
    if constexpr (std::is_same_v<std::decay_t<decltype(Q)>, nrt::LaneUse>) got[j] = v;
  });
  for (std::size_t j = 1; j < x.size(); ++j)
    EXPECT_EQ(got[j], nrt::qpow(x[j], -4) + nrt::qpow(x[j], -6)) << j;
}

// `d2 < sqrt_bound(R)` selects exactly the pairs `std::sqrt(d2) < R` does (codegen's tests_on_d2):
// every d2 within 4 ulps of the bound, for random and special radii.
TEST(SqrtBound, SelectsExactlyThePairsASquareRootWould) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  std::vector<double> radii = {1.0, 2.5, 2.519, 0.1, 3.0, 1e-300, 1e300, 0.0, -1.0};
  for (int k = 0; k < 20000; ++k) radii.push_back(std::pow(2.0, exponent(rng)));
  long checked = 0;
  for (const double R : radii) {
    const double b = nrt::sqrt_bound(R);
    double d2 = R * R;
    for (int k = 0; k < 4; ++k) d2 = std::nextafter(d2, 0.0);
    for (int k = 0; k < 9; ++k, d2 = std::nextafter(d2, HUGE_VAL), ++checked)
      ASSERT_EQ(d2 < b, std::sqrt(d2) < R) << "R " << R << " d2 " << d2;
    ASSERT_EQ(0.0 < b, std::sqrt(0.0) < R) << R;
  }
  EXPECT_GT(checked, 180000);
  EXPECT_TRUE(std::isnan(nrt::sqrt_bound(std::nan(""))));
}

}  // namespace
