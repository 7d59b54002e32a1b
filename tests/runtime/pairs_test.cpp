// nrt::PairList (the shared neighbour list) against the cell loop it replaces, and the lane
// machinery of all-pairs passes (nrt/pairs.hpp): coverage, lane assignment, summation order.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "nrt/case.hpp"
#include "pair_case.hpp"

namespace {

using naut::test::Case3;
using naut::test::fill;

/// The cell loop's candidates of i within reach2, in its order.
std::vector<int> cell_loop(const nrt::Neighbours<3>& nb, const std::vector<nrt::Vec<3>>& r, int i,
                           double reach2) {
  std::vector<int> out;
  nb.for_each_candidate(i, [&](int j) {
    const nrt::Vec<3> d = r[j] - r[i];
    if (nrt::dot(d, d) < reach2) out.push_back(j);
  });
  return out;
}

void expect_list_matches(const nrt::State<Case3>& s, const nrt::Neighbours<3>& nb,
                         const nrt::PairList& list, double reach2) {
  ASSERT_EQ(list.size(), s.n);
  for (int i = 0; i < s.n; ++i) {
    std::vector<int> got;
    for (int k = list.begin(i), e = list.end(i); k < e; ++k) got.push_back(list.at(k));
    ASSERT_EQ(got, cell_loop(nb, s.p.r, i, reach2)) << "particle " << i;
  }
}

TEST(PairList, SameCandidatesInTheSameOrderAsTheCellLoop) {
  nrt::State<Case3> s;
  fill(s, 400, 0, 7u);
  const auto& nb = s.neighbours();
  ASSERT_GT(nb.n_ghost(), 0);  // periodic images and mirrors exist
  for (const double reach : {0.2, 0.13, 0.05}) {
    nrt::PairList list;
    list.build(nb, s.p.r.data(), s.n, reach * reach);
    expect_list_matches(s, nb, list, reach * reach);
  }
}

/// Entries the cell loop keeps over all particles.
std::size_t total_candidates(const nrt::State<Case3>& s, const nrt::Neighbours<3>& nb,
                             double reach2) {
  std::size_t total = 0;
  for (int i = 0; i < s.n; ++i) total += cell_loop(nb, s.p.r, i, reach2).size();
  return total;
}

TEST(PairList, PacksACrowdedParticleWithoutSlackPerParticle) {
  nrt::State<Case3> s;
  fill(s, 300, 120, 11u);  // 120 particles within 0.01 of each other: > 120 candidates each
  const auto& nb = s.neighbours();
  nrt::PairList list;
  list.build(nb, s.p.r.data(), s.n, 0.04);
  int most = 0;
  for (int i = 0; i < s.n; ++i) most = std::max(most, list.count(i));
  EXPECT_GE(most, 120);
  expect_list_matches(s, nb, list, 0.04);
  // Packed rows: the entries (+ 1/16 headroom) and one offset per particle, not n * most slots.
  const std::size_t total = total_candidates(s, nb, 0.04);
  EXPECT_LE(list.bytes(), (total + total / 16 + s.n + 1) * sizeof(int));
  EXPECT_LT(list.bytes(), static_cast<std::size_t>(s.n) * most * sizeof(int) / 2);
  // Rebuilt after the particles moved apart: the same object gives the new candidates.
  fill(s, 420, 0, 12u);
  const auto& nb2 = s.neighbours();
  list.build(nb2, s.p.r.data(), s.n, 0.04);
  expect_list_matches(s, nb2, list, 0.04);
  // And again crowded: the entry array grows to the new count, not to a doubled capacity.
  fill(s, 300, 200, 13u);
  const auto& nb3 = s.neighbours();
  list.build(nb3, s.p.r.data(), s.n, 0.04);
  expect_list_matches(s, nb3, list, 0.04);
  const std::size_t total3 = total_candidates(s, nb3, 0.04);
  EXPECT_LE(list.bytes(), (total3 + total3 / 16 + s.n + 1) * sizeof(int));
}

/// The grid (first: it may resize the arrays for ghosts), then the list, checked.
void rebuild(nrt::State<Case3>& s, nrt::PairList& list, double reach2) {
  const auto& nb = s.neighbours();
  list.build(nb, s.p.r.data(), s.n, reach2);
  expect_list_matches(s, nb, list, reach2);
}

TEST(PairList, RebuiltInOnePassOrCountedWhenARegionOverflows) {
  // Same n as the previous build: the one-pass build (regions from the previous counts); a
  // clump appearing overflows its region, and the counted build takes over.
  for (const int n : {600, 5000}) {  // one region, several regions (2048 particles each)
    nrt::State<Case3> s;
    fill(s, n, 0, 31u);
    nrt::PairList list;
    rebuild(s, list, 0.01);
    EXPECT_EQ(list.passes(), 2);  // no previous counts
    std::mt19937 gen(32u);
    std::uniform_real_distribution<double> u(-1e-4, 1e-4);  // a Verlet-like update
    const double hi[2] = {0.999, 1.099};
    for (int i = 0; i < s.n; ++i)
      for (int a = 0; a < 2; ++a)
        s.p.r[i][a] = std::min(std::max(s.p.r[i][a] + u(gen), 0.0), hi[a]);
    s.stale = true;
    rebuild(s, list, 0.01);
    EXPECT_EQ(list.passes(), 1);
    fill(s, n - 150, 150, 33u);  // the same n, now with a dense clump
    rebuild(s, list, 0.01);
    EXPECT_EQ(list.passes(), 2);  // its region overflowed
    rebuild(s, list, 0.01);       // again: its regions now fit
    EXPECT_EQ(list.passes(), 1);
  }
}

// Without `self` (no pass sums `including self`), every particle's entries are those with self
// minus i itself, in the same order, in the counted and in the one-pass build, and the list
// holds exactly n entries fewer.
TEST(PairList, WithoutSelfLeavesOnlyIOutOfItsOwnEntries) {
  nrt::State<Case3> s;
  fill(s, 3000, 0, 41u);
  const auto& nb = s.neighbours();
  nrt::PairList with, without;
  for (int pass = 1; pass <= 2; ++pass) {  // counted, then one-pass (same n)
    with.build(nb, s.p.r.data(), s.n, 0.01);
    without.build(nb, s.p.r.data(), s.n, 0.01, false);
    EXPECT_EQ(without.passes(), pass == 1 ? 2 : 1);
    long entries_with = 0, entries_without = 0;
    for (int i = 0; i < s.n; ++i) {
      std::vector<int> a, b;
      for (int k = with.begin(i); k < with.end(i); ++k)
        if (with.at(k) != i) a.push_back(with.at(k));
      for (int k = without.begin(i); k < without.end(i); ++k) b.push_back(without.at(k));
      ASSERT_EQ(a, b) << "particle " << i << ", pass " << pass;
      entries_with += with.count(i);
      entries_without += without.count(i);
    }
    EXPECT_EQ(entries_with - entries_without, s.n);
  }
}

/// What a recording pass does (nautc/codegen/step.cpp): the branch-free cursor over the cells.
void record(const nrt::State<Case3>& s, const nrt::Neighbours<3>& nb, nrt::PairList& list,
            double reach2) {
  list.start(s.n);
  for (int i = 0; i < s.n; ++i) {
    int* out = list.slots_of(i);
    const int last = list.slots() - 1;
    int kept = 0;
    nb.for_each_candidate(i, [&](int j) {
      const nrt::Vec<3> d = s.p.r[j] - s.p.r[i];
      out[kept < last ? kept : last] = j;
      kept += nrt::dot(d, d) < reach2 ? 1 : 0;
    });
    list.set_count(i, kept);
  }
}

TEST(PairList, RecordedByAPassThenCompletedWhenAParticleOverflows) {
  nrt::State<Case3> s;
  fill(s, 300, 0, 5u);
  const auto& nb = s.neighbours();
  nrt::PairList list;
  record(s, nb, list, 0.01);
  EXPECT_TRUE(list.complete());  // sparse: about 2 within 0.1, fits in the first 8 slots
  expect_list_matches(s, nb, list, 0.01);
  fill(s, 300, 60, 6u);
  const auto& nb2 = s.neighbours();
  const int before = list.slots();
  record(s, nb2, list, 0.04);
  ASSERT_FALSE(list.complete());  // the clump overflowed: more slots, recorded again
  EXPECT_GT(list.slots(), before);
  list.build(nb2, s.p.r.data(), s.n, 0.04);
  expect_list_matches(s, nb2, list, 0.04);
  EXPECT_TRUE(list.complete());
}

// A recording pass after a half build: the list is then a full one, and its span is that of the
// recorded entries (other positions here), not the half build's cached value.
TEST(PairList, RecordingAfterAHalfBuildIsFullAndRecomputesItsSpan) {
  nrt::State<Case3> s;
  fill(s, 300, 0, 5u);
  nrt::PairList list;
  list.build(s.neighbours(), s.p.r.data(), s.n, 0.01, false, true);
  ASSERT_TRUE(list.half());
  const int half_span = list.half_span();
  fill(s, 300, 60, 6u);
  const auto& nb = s.neighbours();
  record(s, nb, list, 0.04);
  while (!list.complete()) record(s, nb, list, 0.04);
  EXPECT_FALSE(list.half());
  int span = 0;
  for (int i = 0; i < s.n; ++i)
    for (int k = list.begin(i); k < list.end(i); ++k)
      if (list.at(k) < s.n) span = std::max(span, list.at(k) - i);
  EXPECT_NE(span, half_span);
  EXPECT_EQ(list.half_span(), span);
}

TEST(PairLanes, EveryOtherParticleOnceInItsLane) {
  for (const int n : {1, 2, 7, 8, 9, 16, 17, 40}) {
    for (int i = 0; i < n; ++i) {
      std::vector<int> seen(n, 0);
      std::vector<int> lane(n, -1);
      nrt::for_each_other(i, n, [&](const int j, const int l) {
        ++seen[j];
        lane[j] = l;
      });
      for (int j = 0; j < n; ++j) {
        EXPECT_EQ(seen[j], j == i ? 0 : 1) << "n " << n << " i " << i << " j " << j;
        if (j == i) continue;
        const int first = j < i ? 0 : i + 1;  // each half starts at lane 0
        EXPECT_EQ(lane[j], (j - first) % nrt::pair_lanes);
      }
    }
  }
}

TEST(PairLanes, TotalIsAFixedTreeOverTheLanes) {
  // Values whose sum depends on the order: the expected tree gives its own bits.
  alignas(64) nrt::Lanes<nrt::Vec<2>> acc = {};
  const double x[8] = {1e16, 1.0, -1e16, 1.0, 3.0, 1e-3, -3.0, 7.0};
  for (int l = 0; l < 8; ++l) nrt::lane_add(acc, l, nrt::Vec<2>{x[l], 2.0 * x[l]});
  const nrt::Vec<2> t = nrt::lane_total<nrt::Vec<2>>(acc);
  const double tree = ((x[0] + x[1]) + (x[2] + x[3])) + ((x[4] + x[5]) + (x[6] + x[7]));
  EXPECT_EQ(t[0], tree);
  EXPECT_EQ(t[1], 2.0 * tree);  // exact: doubling commutes with every rounding here
  alignas(64) nrt::Lanes<double> one = {};
  nrt::lane_add(one, 3, 2.5);
  nrt::lane_add(one, 3, 0.25);
  EXPECT_EQ(nrt::lane_total<double>(one), 2.75);
  alignas(64) nrt::Lanes<nrt::Mat<2>> m = {};
  nrt::Mat<2> a{};
  a(0, 1) = 4.0;
  a(1, 0) = -1.0;
  nrt::lane_add(m, 5, a);
  nrt::lane_add(m, 0, a);
  const nrt::Mat<2> mt = nrt::lane_total<nrt::Mat<2>>(m);
  EXPECT_EQ(mt(0, 1), 8.0);
  EXPECT_EQ(mt(1, 0), -2.0);
  EXPECT_EQ(mt(0, 0), 0.0);
}

TEST(PairLanes, SoaPositionsCopyEveryAxis) {
  std::vector<nrt::Vec<3>> r = {{1, 2, 3}, {4, 5, 6}, {-1, 0.5, 9}};
  const nrt::SoaPositions<3> x(r.data(), 3);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(x.at(j), r[j]);
}

}  // namespace
