// The each-pair-once schedule of nrt/half_pairs.hpp: every unordered pair in exactly one row
// range for any n, every particle's contributions in an order fixed by n (1 and 2 threads give
// the same bits), and the Q of for_each_in giving +t to i's lanes and ±t to j.
#include "nrt/half_pairs.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <vector>

namespace {

TEST(HalfPairs, TilesAreEvenAndDependOnNOnly) {
  for (int n : {0, 1, 7, 512, 513, 16000}) {
    const nrt::HalfTiles t = nrt::half_tiles(n);
    EXPECT_EQ(t.count % 2, 0) << n;
    EXPECT_EQ(t.size % 8, 0) << n;
    EXPECT_GE(t.count * t.size, n) << n;
  }
}

TEST(HalfPairs, RoundRobinPairsEveryTwoTilesOnce) {
  for (int count : {2, 4, 6, 32}) {
    std::vector<int> seen(count * count, 0);
    for (int r = 0; r < count - 1; ++r) {
      std::vector<int> in_round(count, 0);
      for (int k = 0; k < count / 2; ++k) {
        int a = -1, b = -1;
        nrt::round_pair(count, r, k, a, b);
        ASSERT_NE(a, b);
        ++in_round[a];
        ++in_round[b];
        ++seen[std::min(a, b) * count + std::max(a, b)];
      }
      for (int c = 0; c < count; ++c) EXPECT_EQ(in_round[c], 1) << "round " << r;
    }
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b) EXPECT_EQ(seen[a * count + b], 1) << a << "," << b;
  }
}

TEST(HalfPairs, EveryUnorderedPairIsInExactlyOneRow) {
  for (int n : {0, 1, 2, 9, 100, 511, 512, 513, 1031, 2100}) {
    std::vector<unsigned char> hits(static_cast<std::size_t>(n) * n, 0);
    nrt::half_pairs(n, [&](int i, int jb, int je) {  // rows of one round touch disjoint cells
      for (int j = jb; j < je; ++j) ++hits[std::size_t(std::min(i, j)) * n + std::max(i, j)];
    });
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j)
        ASSERT_EQ(hits[std::size_t(i) * n + j], i == j ? 0 : 1)
            << "n " << n << ": " << i << "," << j;
  }
}

/// Σ_j m_i m_j r_ij / (d² + ε²)^1.5 through half_pairs and for_each_in's Q, as generated code.
std::vector<double> forces(const std::vector<nrt::Vec<3>>& r, const std::vector<double>& m) {
  const int n = static_cast<int>(r.size());
  const nrt::SoaPositions<3> X(r.data(), n);
  nrt::HalfSum<nrt::Vec<3>> H(n);
  nrt::half_pairs(n, [&](const int i, const int jb, const int je) {
    alignas(64) nrt::Lanes<nrt::Vec<3>> s_l = {};
    const nrt::Vec<3> r_i = r[i];
    nrt::for_each_in(jb, je, [&](const int j, int, auto& Q) {
      const nrt::Vec<3> r_ij = X.at(j) - r_i;
      const nrt::Vec<3> term = (m[i] * m[j] * Q.qpow(nrt::dot(r_ij, r_ij) + 0.01, -6)) * r_ij;
      Q.add(s_l, term);
      Q.sub_at(H, j, term);
    });
    H.add(i, nrt::lane_total<nrt::Vec<3>>(s_l));
  });
  std::vector<double> out;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) out.push_back(H.at(i)[c]);
  return out;
}

TEST(HalfPairs, OneAndTwoThreadsGiveTheSameBitsAndTheDirectSum) {
  const int n = 1100;  // above parallel_min_pair: the rounds really go to the threads
  std::vector<nrt::Vec<3>> r(n);
  std::vector<double> m(n);
  for (int i = 0; i < n; ++i) {
    r[i] = nrt::Vec<3>{{std::sin(1.3 * i), std::cos(0.7 * i), std::sin(0.31 * i + 1)}};
    m[i] = 1 + 0.5 * std::sin(2.1 * i);
  }
  omp_set_num_threads(1);
  const std::vector<double> one = forces(r, m);
  omp_set_num_threads(2);
  const std::vector<double> two = forces(r, m);
  ASSERT_EQ(one, two);
  double worst = 0, scale = 0, total[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    nrt::Vec<3> f{};
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const nrt::Vec<3> r_ij = r[j] - r[i];
      f = f + (m[i] * m[j] / std::pow(nrt::dot(r_ij, r_ij) + 0.01, 1.5)) * r_ij;
    }
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(one[3 * i + c] - f[c]));
      scale = std::max(scale, std::abs(f[c]));
      total[c] += one[3 * i + c];
    }
  }
  EXPECT_LT(worst, 1e-12 * scale);
  for (double t : total) EXPECT_LT(std::abs(t), 1e-12 * scale * n);  // Newton's third law
}

TEST(HalfPairs, SymmetricTermsGoToBothEnds) {
  const int n = 300;
  std::vector<nrt::Vec<3>> r(n);
  for (int i = 0; i < n; ++i) r[i] = nrt::Vec<3>{{1.0 * i, 0.0, 0.0}};
  nrt::HalfSum<double> H(n);
  nrt::half_pairs(n, [&](const int i, const int jb, const int je) {
    alignas(64) nrt::Lanes<double> s_l = {};
    nrt::for_each_in(jb, je, [&](const int j, int, auto& Q) {
      Q.add(s_l, 1.0);
      Q.add_at(H, j, 1.0);
      (void)j;
    });
    H.add(i, nrt::lane_total<double>(s_l));
  });
  for (int i = 0; i < n; ++i) EXPECT_EQ(H.at(i), n - 1.0) << i;  // every other particle once
}

}  // namespace
