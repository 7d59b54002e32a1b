// Counter-based random numbers and deterministic reductions.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "nrt/reduce.hpp"
#include "nrt/rng.hpp"

namespace {

TEST(Rng, UniformMeanVarianceAndRange) {
  const int n = 1000000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = nrt::uniform(42, i, 7, 3, -2.0, 4.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 4.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // U(-2, 4): mean 1, variance 3; standard errors sqrt(3/n) ~ 1.7e-3 and ~ 3.8e-3.
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(var, 3.0, 0.02);
}

TEST(Rng, ChiSquareAlongEachKey) {
  // 64 bins, 256000 draws varying one key at a time: chi^2 with 63 dof, mean 63, sd ~ 11.2;
  // the bound 130 is about 6 sd (never fails by chance in practice).
  for (int key = 0; key < 4; ++key) {
    std::vector<int> bins(64, 0);
    const int n = 256000;
    for (int k = 0; k < n; ++k) {
      const std::uint64_t seed = key == 0 ? k : 1, id = key == 1 ? k : 2, site = key == 2 ? k : 3,
                          step = key == 3 ? k : 4;
      ++bins[static_cast<int>(nrt::uniform01(seed, id, site, step) * 64)];
    }
    double chi2 = 0;
    for (int b : bins) chi2 += (b - n / 64.0) * (b - n / 64.0) / (n / 64.0);
    EXPECT_LT(chi2, 130.0) << "key " << key;
  }
}

TEST(Rng, SerialCorrelationIsSmall) {
  // Correlation of consecutive draws along ids and along steps: |rho| ~ 1/sqrt(n) = 1e-3.
  const int n = 1000000;
  for (int along_step = 0; along_step < 2; ++along_step) {
    double sxy = 0, sx = 0, sxx = 0;
    double prev = nrt::uniform01(9, 0, 1, 0);
    for (int k = 1; k < n; ++k) {
      const double u = along_step ? nrt::uniform01(9, 5, 1, k) : nrt::uniform01(9, k, 1, 0);
      sxy += prev * u;
      sx += u;
      sxx += u * u;
      prev = u;
    }
    const double m = sx / n, var = sxx / n - m * m;
    EXPECT_LT(std::abs((sxy / n - m * m) / var), 0.006);
  }
  // Different seeds, sites and steps give different streams.
  EXPECT_NE(nrt::random_bits(1, 2, 3, 4), nrt::random_bits(2, 2, 3, 4));
  EXPECT_NE(nrt::random_bits(1, 2, 3, 4), nrt::random_bits(1, 2, 4, 4));
  EXPECT_NE(nrt::random_bits(1, 2, 3, 4), nrt::random_bits(1, 2, 3, 5));
  EXPECT_NE(nrt::random_bits(0, 1, 0, 0), nrt::random_bits(0, 0, 1, 0));
}

TEST(Rng, IndependentOfThreadCount) {
  const int n = 100000;
  std::vector<double> a(n), b(n);
  omp_set_num_threads(1);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) a[i] = nrt::uniform(5, i, 2, 11, 0.0, 1.0);
  omp_set_num_threads(2);
#pragma omp parallel for schedule(dynamic, 7)
  for (int i = 0; i < n; ++i) b[i] = nrt::uniform(5, i, 2, 11, 0.0, 1.0);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), n * sizeof(double)));
}

double bits_sum(int threads, int n) {
  omp_set_num_threads(threads);
  return nrt::reduce_sum(n, [](int i) { return std::sin(i * 0.37) * 1e3 + 1.0 / (i + 1); });
}

TEST(Reduce, SameBitsOnOneAndTwoThreads) {
  for (int n : {0, 1, 100, 2048, 2049, 50000, 123457}) {
    const double s1 = bits_sum(1, n), s2 = bits_sum(2, n);
    EXPECT_EQ(0, std::memcmp(&s1, &s2, sizeof(double))) << "n = " << n;
  }
  auto vec_sum = [](int threads) {
    omp_set_num_threads(threads);
    return nrt::reduce_sum(70000, [](int i) { return nrt::Vec<3>{{i * 0.1, std::cos(i), 1e-3}}; });
  };
  const nrt::Vec<3> v1 = vec_sum(1), v2 = vec_sum(2);
  EXPECT_EQ(0, std::memcmp(&v1, &v2, sizeof v1));
  auto mat_mean = [](int threads) {
    omp_set_num_threads(threads);
    return nrt::reduce_mean(9000, [](int i) {
      return nrt::Mat<2>{{{i * 1.0, 1}, {std::sin(i), 2}}};
    });
  };
  const nrt::Mat<2> m1 = mat_mean(1), m2 = mat_mean(2);
  EXPECT_EQ(0, std::memcmp(&m1, &m2, sizeof m1));
  EXPECT_NEAR(m1(0, 0), 4499.5, 1e-9);
  EXPECT_DOUBLE_EQ(m1(1, 1), 2.0);
}

TEST(Reduce, Values) {
  omp_set_num_threads(2);
  const int n = 10000;
  EXPECT_DOUBLE_EQ(nrt::reduce_sum(n, [](int i) { return double(i); }), n * (n - 1) / 2.0);
  EXPECT_DOUBLE_EQ(nrt::reduce_mean(n, [](int i) { return double(i); }), (n - 1) / 2.0);
  EXPECT_DOUBLE_EQ(nrt::reduce_max(n, [](int i) { return std::sin(i * 1.0); }), [] {
    double m = -1e300;
    for (int i = 0; i < 10000; ++i) m = std::max(m, std::sin(i * 1.0));
    return m;
  }());
  EXPECT_DOUBLE_EQ(nrt::reduce_min(n, [](int i) { return i == 7777 ? -5.0 : 1.0; }), -5.0);
  EXPECT_EQ(nrt::reduce_max(0, [](int) { return 1.0; }), -INFINITY);
  EXPECT_EQ(nrt::reduce_min(0, [](int) { return 1.0; }), INFINITY);
  EXPECT_EQ(nrt::reduce_mean(0, [](int) { return 1.0; }), 0.0);
  EXPECT_TRUE(std::isnan(nrt::reduce_max(n, [](int i) { return i == 9000 ? NAN : 0.0; })));
  EXPECT_TRUE(std::isnan(nrt::reduce_min(n, [](int i) { return i == 3 ? NAN : 0.0; })));
}

}  // namespace
