// nrt::VerletList: kept while every particle is within skin/2 of its reference position, rebuilt
// otherwise; a fresh object on a copy of the state (a restart) rebuilds the very same list.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "nrt/case.hpp"
#include "nrt/verlet.hpp"

namespace {

using nrt::Boundary;
using V3 = nrt::Vec<3>;

struct VCase {
  static constexpr int dim = 3;
  struct Fields : nrt::Particles<3> {
    std::vector<V3> nrt_list_r;
    template <class F>
    void visit(F&& f) {
      f("nrt.list_r", nrt_list_r, nrt::FieldTraits{false, true});
    }
  };
  struct Globals {
    double dt = 1.0;
    template <class F>
    void visit(F&& f) {
      f("dt", dt, nrt::GlobalKind::var);
    }
  };
};
using VState = nrt::State<VCase>;

constexpr double kCell = 0.2, kReach = 0.16;  // skin 0.04 (the cell width is exactly 0.2)

void setup(VState& s) {
  nrt::CaseInfo<3> info;
  info.domain.min = V3{0.0, 0.0, 0.0};
  info.domain.max = V3{1.0, 1.0, 1.0};
  info.domain.cell = V3::splat(kCell);
  info.domain.boundary[0] = Boundary::periodic;
  info.domain.boundary[1] = Boundary::symmetric;
  info.domain.boundary[2] = Boundary::cutoff;
  s.setup(info);
}

void fill(VState& s, int n, unsigned seed) {
  setup(s);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  s.resize_arrays(n);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    s.p.r[i] = V3{u(gen), u(gen), u(gen)};
    s.p.id[i] = i;
    s.p.gid[i] = 0;
  }
  s.next_id = n;
  s.stale = true;
}

/// Moves every particle by at most `step` (a fixed pseudo-random direction per id).
void jiggle(VState& s, double step, unsigned seed) {
  for (int i = 0; i < s.n; ++i) {
    std::mt19937 gen(seed * 7919u + static_cast<unsigned>(s.p.id[i]));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const V3 d{u(gen), u(gen), u(gen)};
    s.p.r[i] += step / std::sqrt(3.0) * d;
  }
}

/// The list of every particle as source ids (stable across orders).
std::vector<std::vector<long>> by_id(const VState& s, const nrt::PairList& list) {
  std::vector<std::vector<long>> out(s.n);
  for (int i = 0; i < s.n; ++i)
    for (int k = list.begin(i), e = list.end(i); k < e; ++k)
      out[i].push_back(static_cast<long>(s.p.id[list.at(k)]));
  return out;
}

/// Every pair within kReach now (ghosts included, from a fresh grid on a copy) is in the list.
void expect_complete(const VState& s, const nrt::PairList& list) {
  VState fresh;
  setup(fresh);
  fresh.resize_arrays(s.n);
  fresh.n = s.n;
  for (int i = 0; i < s.n; ++i) {
    fresh.p.r[i] = s.p.r[i];
    fresh.p.id[i] = s.p.id[i];
  }
  fresh.stale = true;
  const auto& nb = fresh.neighbours();
  std::vector<int> index_of(s.n);  // id -> index in s
  for (int i = 0; i < s.n; ++i) index_of[s.p.id[i]] = i;
  for (int a = 0; a < fresh.n; ++a) {
    const int i = index_of[fresh.p.id[a]];
    std::vector<V3> have;  // positions of the pairs of i in the list, now
    for (int k = list.begin(i), e = list.end(i); k < e; ++k) have.push_back(s.p.r[list.at(k)]);
    nb.for_each_candidate(a, [&](int b) {
      const V3 d = fresh.p.r[b] - fresh.p.r[a];
      if (!(nrt::dot(d, d) < kReach * kReach)) return;
      bool found = false;
      for (const V3& x : have) found = found || x == fresh.p.r[b];
      EXPECT_TRUE(found) << "id " << fresh.p.id[a] << " misses a neighbour";
    });
  }
}

TEST(VerletList, KeptWithinHalfTheSkinAndStillComplete) {
  VState s;
  fill(s, 500, 3u);
  nrt::VerletList<3> vl;
  vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach);
  EXPECT_EQ(vl.builds(), 1);
  for (int step = 0; step < 4; ++step) {  // 4 x 0.004 = 0.016 < 0.49 x skin
    jiggle(s, 0.004, step + 1u);
    s.moved();
    vl.moved(s, s.p.r, s.p.nrt_list_r, kReach);
    EXPECT_FALSE(s.stale);
    const nrt::PairList& list = vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach);
    EXPECT_EQ(vl.builds(), 1);
    expect_complete(s, list);
  }
  EXPECT_EQ(vl.kept(), 4);
  // Ghost positions follow the current r: a periodic image in x is shifted by the box length,
  // a mirror in y is reflected, z (cutoff) is copied.
  const auto& g = s.grid().ghosts();
  ASSERT_FALSE(g.empty());
  for (std::size_t k = 0; k < g.size(); ++k) {
    const V3 x = s.p.r[s.n + static_cast<int>(k)], src = s.p.r[g[k].src];
    const double dx = std::abs(x[0] - src[0]);
    EXPECT_TRUE(dx < 1e-12 || std::abs(dx - 1.0) < 1e-12) << "ghost " << k;
    if (g[k].mirror & 2u)
      EXPECT_TRUE(std::abs(x[1] + src[1]) < 1e-12 || std::abs(x[1] - (2.0 - src[1])) < 1e-12);
    else
      EXPECT_EQ(x[1], src[1]);
    EXPECT_EQ(x[2], src[2]);
  }
}

TEST(VerletList, RebuiltFromTheCurrentPositionsWhenOneMovedTooFar) {
  VState s;
  fill(s, 300, 4u);
  nrt::VerletList<3> vl;
  vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach);
  s.p.r[7][0] += 0.03;  // more than 0.49 x skin
  s.moved();
  vl.moved(s, s.p.r, s.p.nrt_list_r, kReach);
  EXPECT_TRUE(s.stale);
  const nrt::PairList& list = vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach);
  EXPECT_EQ(vl.builds(), 2);
  EXPECT_EQ(vl.kept(), 0);
  for (int i = 0; i < s.n; ++i) EXPECT_EQ(s.p.nrt_list_r[i], s.p.r[i]);
  expect_complete(s, list);
}

TEST(VerletList, ARestartedCopyRebuildsTheSameListInTheSameOrder) {
  VState s;
  fill(s, 400, 5u);
  nrt::VerletList<3> vl;
  vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach);
  jiggle(s, 0.006, 9u);
  s.moved();
  vl.moved(s, s.p.r, s.p.nrt_list_r, kReach);
  ASSERT_FALSE(s.stale);
  const auto kept = by_id(s, vl.prepare(s, s.p.r, s.p.nrt_list_r, kReach));
  // A "restart": the arrays as a snapshot holds them (order, r, id, reference positions).
  VState t;
  setup(t);
  t.resize_arrays(s.n);
  t.n = s.n;
  for (int i = 0; i < s.n; ++i) {
    t.p.r[i] = s.p.r[i];
    t.p.id[i] = s.p.id[i];
    t.p.nrt_list_r[i] = s.p.nrt_list_r[i];
  }
  t.stale = true;
  nrt::VerletList<3> fresh;
  const auto rebuilt = by_id(t, fresh.prepare(t, t.p.r, t.p.nrt_list_r, kReach));
  for (int i = 0; i < s.n; ++i) ASSERT_EQ(t.p.id[i], s.p.id[i]) << "the order changed";
  EXPECT_EQ(rebuilt, kept);
  for (int i = 0; i < t.n + t.grid().n_ghost(); ++i) EXPECT_EQ(t.p.r[i], s.p.r[i]);
}

TEST(VerletList, NoSkinMeansARebuildAfterEveryUpdate) {
  VState s;
  fill(s, 200, 6u);
  nrt::VerletList<3> vl;
  vl.prepare(s, s.p.r, s.p.nrt_list_r, kCell);  // reach == cell width: skin 0
  jiggle(s, 1e-9, 1u);
  s.moved();
  vl.moved(s, s.p.r, s.p.nrt_list_r, kCell);
  EXPECT_TRUE(s.stale);
  vl.prepare(s, s.p.r, s.p.nrt_list_r, kCell);
  EXPECT_EQ(vl.builds(), 2);
}

}  // namespace
