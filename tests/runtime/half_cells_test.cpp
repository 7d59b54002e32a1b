// Neighbour passes that visit each pair once (nrt/half_cells.hpp): the half pair list against
// the full one, the blocks' span, and a pass's sums against the full loop's, on 1 and 2
// threads (the same bits) and with the full list read with j <= i skipped.
#include <gtest/gtest.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <random>
#include <vector>

#include "nrt/case.hpp"
#include "pair_case.hpp"

namespace {

using V = nrt::Vec<3>;

using naut::test::Case3;

void fill(nrt::State<Case3>& s, int n, double cell, unsigned seed) {
  naut::test::fill(s, n, 0, seed, cell);
}

std::vector<int> row(const nrt::PairList& L, int i) {
  std::vector<int> out;
  for (int k = L.begin(i), e = L.end(i); k < e; ++k) out.push_back(L.at(k));
  return out;
}

TEST(HalfList, HoldsTheFullListsEntriesAfterIInTheirOrder) {
  nrt::State<Case3> s;
  fill(s, 3000, 0.1, 3u);
  const auto& nb = s.neighbours();
  ASSERT_GT(nb.n_ghost(), 0);
  nrt::PairList full, half;
  for (int pass = 1; pass <= 2; ++pass) {  // counted, then one-pass (same n)
    full.build(nb, s.p.r.data(), s.n, 0.01, false);
    half.build(nb, s.p.r.data(), s.n, 0.01, true, true);  // `self` is ignored: never j == i
    EXPECT_TRUE(half.half());
    EXPECT_EQ(half.passes(), pass == 1 ? 2 : 1);
    long ghosts = 0, entries_full = 0, entries_half = 0;
    for (int i = 0; i < s.n; ++i) {
      std::vector<int> expect;
      for (const int j : row(full, i)) {
        if (j > i) expect.push_back(j);
        ghosts += j >= s.n ? 1 : 0;
      }
      ASSERT_EQ(row(half, i), expect) << "particle " << i << ", pass " << pass;
      entries_full += full.count(i);
      entries_half += half.count(i);
    }
    EXPECT_GT(ghosts, 0);
    // each real pair once instead of twice; every ghost entry kept
    EXPECT_EQ(2 * (entries_half - ghosts), entries_full - ghosts);
  }
}

TEST(HalfList, SpanIsTheLargestDistanceToARealPartner) {
  nrt::State<Case3> s;
  fill(s, 2000, 0.1, 5u);
  const auto& nb = s.neighbours();
  nrt::PairList half;
  half.build(nb, s.p.r.data(), s.n, 0.01, false, true);
  int span = 0;
  for (int i = 0; i < s.n; ++i)
    for (const int j : row(half, i))
      if (j < s.n) span = std::max(span, j - i);
  EXPECT_GT(span, 0);
  EXPECT_EQ(half.half_span(), span);
  const nrt::HalfBlocks b = nrt::half_blocks(half, s.n);
  EXPECT_GE(b.colours, 2);
  EXPECT_LE(b.colours, nrt::HalfBlocks::max_colours);
  EXPECT_GT(b.size * (b.colours - 1), span);
  EXPECT_EQ(b.end(b.count - 1), s.n);
  int blocks = 0;
  for (int c = 0; c < b.colours; ++c) blocks += b.in_phase(c);
  EXPECT_EQ(blocks, b.count);
  for (int i = 0; i < s.n; ++i)  // a row of block k writes blocks k ... k + colours - 1 only
    for (const int j : row(half, i)) {
      if (j < s.n) {
        EXPECT_LT(j / b.size, i / b.size + b.colours);
      }
    }
}

/// The test's pair terms: antisymmetric f = r_ij (1 - d2/h2)^2, symmetric g = (1 - d2/h2)^3.
struct Terms {
  std::vector<V> f;
  std::vector<double> g;
};

double weight(double d2) {
  return 1.0 - d2 / 0.01;
}

/// Every ordered pair of the full list (the reference).
Terms full_pass(const nrt::State<Case3>& s, const nrt::PairList& L) {
  Terms t{std::vector<V>(s.n), std::vector<double>(s.n)};
  for (int i = 0; i < s.n; ++i)
    for (const int j : row(L, i)) {
      const V r_ij = s.p.r[j] - s.p.r[i];
      const double w = weight(nrt::dot(r_ij, r_ij));
      t.f[i] += (w * w) * r_ij;
      t.g[i] += w * w * w;
    }
  return t;
}

/// Each pair once through nrt::half_cells, as generated code writes it.
Terms half_pass(const nrt::State<Case3>& s, const nrt::PairList& L) {
  const int n = s.n;
  std::vector<V> hf;
  std::vector<double> hg;
  nrt::zero_sums(hf, n);
  nrt::zero_sums(hg, n);
  V* const F = hf.data();
  double* const G = hg.data();
  nrt::half_cells(L, n, [&](const int i) {
    V f{};
    double g = 0.0;
    for (int k = L.begin(i), e = L.end(i); k < e; ++k) {
      const int j = L.at(k);
      if (j <= i) continue;  // a full list: the entries after i only
      const V r_ij = s.p.r[j] - s.p.r[i];
      const double w = weight(nrt::dot(r_ij, r_ij));
      const V tf = (w * w) * r_ij;
      const double tg = w * w * w;
      f += tf;
      g += tg;
      if (j < n) {
        F[j] -= tf;
        G[j] += tg;
      }
    }
    F[i] += f;
    G[i] += g;
  });
  return Terms{hf, hg};
}

void set_threads(int t) {
#ifdef _OPENMP
  omp_set_num_threads(t);
#else
  (void)t;
#endif
}

TEST(HalfCells, SumsEqualTheFullLoopsAndTheSameBitsOnAnyThreadCount) {
  nrt::State<Case3> s;
  fill(s, 6000, 0.1, 9u);  // > parallel_min_cells, and more than four blocks
  const auto& nb = s.neighbours();
  nrt::PairList full, half;
  full.build(nb, s.p.r.data(), s.n, 0.01, false);
  half.build(nb, s.p.r.data(), s.n, 0.01, false, true);
  const nrt::HalfBlocks b = nrt::half_blocks(half, s.n);
  ASSERT_GE(b.count, 2 * b.colours);  // two threads really share the phases
  const Terms ref = full_pass(s, full);
  set_threads(1);
  const Terms one = half_pass(s, half);
  set_threads(2);
  const Terms two = half_pass(s, half);
  const Terms skipped = half_pass(s, full);  // the full list with j <= i skipped
  set_threads(1);
  double fmax = 0.0, gmax = 0.0;
  for (int i = 0; i < s.n; ++i) {
    fmax = std::max(fmax, nrt::norm(ref.f[i]));
    gmax = std::max(gmax, std::fabs(ref.g[i]));
  }
  ASSERT_GT(fmax, 0.0);
  for (int i = 0; i < s.n; ++i) {
    ASSERT_LE(nrt::norm(one.f[i] - ref.f[i]), 1e-13 * fmax) << i;
    ASSERT_LE(std::fabs(one.g[i] - ref.g[i]), 1e-13 * gmax) << i;
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(one.f[i][a], two.f[i][a]) << i;      // bit for bit
      ASSERT_EQ(one.f[i][a], skipped.f[i][a]) << i;  // the same terms in the same order
    }
    ASSERT_EQ(one.g[i], two.g[i]) << i;
    ASSERT_EQ(one.g[i], skipped.g[i]) << i;
  }
}

TEST(HalfCells, EveryParticleOnceAndNoneWhenEmpty) {
  nrt::State<Case3> s;
  fill(s, 5000, 0.1, 13u);
  const auto& nb = s.neighbours();
  nrt::PairList half;
  half.build(nb, s.p.r.data(), s.n, 0.01, false, true);
  std::vector<int> seen(s.n, 0);
  set_threads(2);
  nrt::half_cells(half, s.n, [&](const int i) { ++seen[i]; });  // each i by one thread
  set_threads(1);
  for (int i = 0; i < s.n; ++i) ASSERT_EQ(seen[i], 1) << i;
  nrt::PairList none;
  int calls = 0;
  nrt::half_cells(none, 0, [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
