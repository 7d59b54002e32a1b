// Domain confinement, cell-list sorting, ghosts (periodic images, symmetric mirrors) and the
// neighbour loop against brute force in 1/2/3-D with mixed boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>
#include <vector>

#include "nrt/case.hpp"
#include "nrt/io.hpp"

namespace {

using nrt::Boundary;

template <int D>
struct TestCase {
  static constexpr int dim = D;
  struct Fields : nrt::Particles<D> {
    std::vector<double> tag, w;
    std::vector<nrt::Vec<D>> v;
    std::vector<nrt::Mat<D>> A;
    template <class F>
    void visit(F&& f) {
      f("tag", tag, nrt::FieldTraits{});
      f("w", w, nrt::FieldTraits{.antisymmetric = true});
      f("v", v, nrt::FieldTraits{});
      f("A", A, nrt::FieldTraits{});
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

template <int D>
using TestState = nrt::State<TestCase<D>>;

template <int D>
nrt::CaseInfo<D> make_info(const nrt::Vec<D>& lo, const nrt::Vec<D>& hi, double cell,
                           const Boundary (&b)[D]) {
  nrt::CaseInfo<D> info;
  info.domain.min = lo;
  info.domain.max = hi;
  info.domain.cell = nrt::Vec<D>::splat(cell);
  for (int a = 0; a < D; ++a) info.domain.boundary[a] = b[a];
  return info;
}

/// Puts particles at `pos` (ids 0..), with tag = 10*id, w = id + 1, v and A from the id.
template <int D>
void place(TestState<D>& s, const std::vector<nrt::Vec<D>>& pos) {
  const int n = static_cast<int>(pos.size());
  s.resize_arrays(n);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    s.p.r[i] = pos[i];
    s.p.id[i] = i;
    s.p.gid[i] = i % 3;
    s.p.tag[i] = 10.0 * i;
    s.p.w[i] = i + 1.0;
    for (int a = 0; a < D; ++a) s.p.v[i][a] = 100.0 * i + a + 1;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) s.p.A[i](r, c) = 1000.0 * i + 10 * r + c + 1;
  }
  s.next_id = n;
  s.stale = true;
}

/// All (source id, distance) pairs within radius of every particle, by brute force over the
/// images of every particle (periodic shifts, mirrors, and their combinations across axes).
template <int D>
std::vector<std::vector<std::pair<long, double>>> brute(const nrt::Domain<D>& dom,
                                                        const std::vector<nrt::Vec<D>>& pos,
                                                        double radius) {
  const int n = static_cast<int>(pos.size());
  std::vector<std::vector<std::pair<long, double>>> out(n);
  int combos = 1;
  for (int a = 0; a < D; ++a) combos *= 3;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < combos; ++c) {
        nrt::Vec<D> x = pos[j];
        int rest = c;
        bool ok = true;
        for (int a = 0; a < D; ++a) {
          const int choice = rest % 3;
          rest /= 3;
          if (choice == 0) continue;
          const double L = dom.max[a] - dom.min[a];
          switch (dom.boundary[a]) {
            case Boundary::periodic:
              x[a] += choice == 1 ? L : -L;
              break;
            case Boundary::symmetric:
              x[a] = choice == 1 ? 2 * dom.min[a] - x[a] : 2 * dom.max[a] - x[a];
              break;
            case Boundary::cutoff:
              ok = false;
              break;
          }
        }
        if (!ok) continue;
        const double d = nrt::norm(x - pos[i]);
        if (d > 0 && d < radius) out[i].emplace_back(j, d);
      }
  for (auto& v : out) std::sort(v.begin(), v.end());
  return out;
}

template <int D>
void check_against_brute(const Boundary (&b)[D], unsigned seed, int n, double radius) {
  nrt::Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = -0.3 + 0.1 * a;
    hi[a] = lo[a] + 1.0 + 0.07 * a;  // not a multiple of the cell size
  }
  TestState<D> s;
  s.setup(make_info<D>(lo, hi, 0.23, b));
  std::mt19937 gen(seed);
  std::vector<nrt::Vec<D>> pos(n);
  for (auto& x : pos)
    for (int a = 0; a < D; ++a) x[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(gen);
  place(s, pos);
  const auto& nb = s.neighbours();
  ASSERT_EQ(s.n, n);
  ASSERT_EQ(s.p.r.size(), static_cast<std::size_t>(n + nb.n_ghost()));
  const auto expected = brute<D>(s.info().domain, pos, radius);
  for (int i = 0; i < s.n; ++i) {
    std::vector<std::pair<long, double>> got;
    nb.for_each_candidate(i, [&](int j) {
      const double d = nrt::norm(s.p.r[j] - s.p.r[i]);
      if (d > 0 && d < radius) got.emplace_back(static_cast<long>(s.p.id[j]), d);
    });
    std::sort(got.begin(), got.end());
    const auto& want = expected[s.p.id[i]];
    ASSERT_EQ(got.size(), want.size()) << "particle id " << s.p.id[i];
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].first, want[k].first);
      EXPECT_NEAR(got[k].second, want[k].second, 1e-12);
    }
  }
  // Sorted by cell, and every field moved with its particle.
  for (int i = 0; i < s.n; ++i) {
    EXPECT_EQ(s.p.tag[i], 10.0 * s.p.id[i]);
    EXPECT_EQ(s.p.r[i], pos[s.p.id[i]]);
    if (i > 0) {
      EXPECT_LE(nb.cell_of(i - 1), nb.cell_of(i));
    }
  }
}

TEST(Neighbours, BruteForce1D) {
  check_against_brute<1>({Boundary::periodic}, 1, 40, 0.23);
  check_against_brute<1>({Boundary::symmetric}, 2, 40, 0.2);
  check_against_brute<1>({Boundary::cutoff}, 3, 40, 0.23);
}

TEST(Neighbours, BruteForce2D) {
  check_against_brute<2>({Boundary::periodic, Boundary::symmetric}, 4, 300, 0.23);
  check_against_brute<2>({Boundary::symmetric, Boundary::cutoff}, 5, 300, 0.23);
  check_against_brute<2>({Boundary::periodic, Boundary::periodic}, 6, 300, 0.17);
  check_against_brute<2>({Boundary::symmetric, Boundary::symmetric}, 7, 300, 0.23);
  check_against_brute<2>({Boundary::cutoff, Boundary::cutoff}, 11, 300, 0.23);  // starts only
}

TEST(Neighbours, BruteForce3D) {
  check_against_brute<3>({Boundary::periodic, Boundary::symmetric, Boundary::cutoff}, 8, 600, 0.23);
  check_against_brute<3>({Boundary::symmetric, Boundary::symmetric, Boundary::symmetric}, 9, 500,
                         0.23);
  check_against_brute<3>({Boundary::periodic, Boundary::periodic, Boundary::periodic}, 10, 500,
                         0.2);
  // No ghosts: the cell ranges are one array of starts.
  check_against_brute<3>({Boundary::cutoff, Boundary::cutoff, Boundary::cutoff}, 12, 600, 0.23);
}

TEST(Neighbours, MirroredGhostFlipsNormalComponent) {
  TestState<2> s;
  s.setup(make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                       {Boundary::periodic, Boundary::symmetric}));
  place<2>(s, {nrt::Vec<2>{{0.5, 0.05}}, nrt::Vec<2>{{0.5, 0.5}}});
  const auto& nb = s.neighbours();
  s.refresh(s.p.v);
  s.refresh(s.p.A);
  s.refresh(s.p.w, true);
  s.refresh(s.p.tag);
  ASSERT_EQ(nb.n_ghost(), 1);
  const int g = s.n;
  EXPECT_EQ(s.p.id[g], 0);
  EXPECT_EQ(s.p.r[g], (nrt::Vec<2>{{0.5, -0.05}}));
  EXPECT_EQ(s.p.v[g], (nrt::Vec<2>{{1, -2}}));               // normal (y) component flipped
  EXPECT_EQ(s.p.A[g], (nrt::Mat<2>{{{1, -2}, {-11, 12}}}));  // F A F, F = diag(1, -1)
  EXPECT_EQ(s.p.w[g], -1.0);                                 // antisymmetric: negated
  EXPECT_EQ(s.p.tag[g], 0.0);
}

TEST(Neighbours, CornerGhostsCombineAxes) {
  TestState<2> s;
  s.setup(make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                       {Boundary::symmetric, Boundary::symmetric}));
  place<2>(s, {nrt::Vec<2>{{0.05, 0.1}}});
  s.neighbours();
  s.refresh(s.p.v);
  s.refresh(s.p.w, true);
  ASSERT_EQ(s.grid().n_ghost(), 3);
  std::vector<std::pair<nrt::Vec<2>, std::pair<nrt::Vec<2>, double>>> ghosts;
  for (int g = 1; g < 4; ++g) ghosts.push_back({s.p.r[g], {s.p.v[g], s.p.w[g]}});
  auto has = [&](nrt::Vec<2> r, nrt::Vec<2> v, double w) {
    for (auto& [gr, rest] : ghosts)
      if (nrt::norm(gr - r) < 1e-15 && rest.first == v && rest.second == w) return true;
    return false;
  };
  EXPECT_TRUE(has(nrt::Vec<2>{{-0.05, 0.1}}, nrt::Vec<2>{{-1, 2}}, -1.0));
  EXPECT_TRUE(has(nrt::Vec<2>{{0.05, -0.1}}, nrt::Vec<2>{{1, -2}}, -1.0));
  EXPECT_TRUE(has(nrt::Vec<2>{{-0.05, -0.1}}, nrt::Vec<2>{{-1, -2}}, 1.0));  // two mirrors
}

TEST(Neighbours, PeriodicImageIsShiftedCopy) {
  TestState<3> s;
  s.setup(make_info<3>(nrt::Vec<3>{{0, 0, 0}}, nrt::Vec<3>{{1, 2, 1}}, 0.25,
                       {Boundary::cutoff, Boundary::periodic, Boundary::cutoff}));
  place<3>(s, {nrt::Vec<3>{{0.5, 1.9, 0.5}}, nrt::Vec<3>{{0.5, 0.05, 0.5}}});
  const auto& nb = s.neighbours();
  s.refresh(s.p.v);
  s.refresh(s.p.w, true);
  ASSERT_EQ(nb.n_ghost(), 2);
  for (int g = s.n; g < s.n + 2; ++g) {
    const int src = s.p.id[g] == s.p.id[0] ? 0 : 1;
    const double shift = s.p.r[src][1] > 1 ? -2.0 : 2.0;
    EXPECT_EQ(s.p.r[g], (s.p.r[src] + nrt::Vec<3>{{0, shift, 0}}));
    EXPECT_EQ(s.p.v[g], s.p.v[src]);
    EXPECT_EQ(s.p.w[g], s.p.w[src]);  // no mirror: no sign change
  }
  // The two are neighbours through the periodic face (distance 0.15).
  int count = 0;
  nb.for_each_candidate(0, [&](int j) {
    const double d = nrt::norm(s.p.r[j] - s.p.r[0]);
    count += d > 0 && d < 0.25;
  });
  EXPECT_EQ(count, 1);
}

TEST(Domain, ConfineWrapsReflectsRemoves) {
  nrt::Domain<3> dom;
  dom.min = nrt::Vec<3>{{0, -1, 0}};
  dom.max = nrt::Vec<3>{{2, 1, 1}};
  dom.cell = nrt::Vec<3>::splat(0.5);
  dom.boundary[0] = Boundary::periodic;
  dom.boundary[1] = Boundary::symmetric;
  dom.boundary[2] = Boundary::cutoff;
  for (int axis = 0; axis < 3; ++axis) {
    nrt::Domain<3> d = dom;
    d.boundary[0] = d.boundary[1] = d.boundary[2] = Boundary::cutoff;
    d.boundary[axis] = Boundary::periodic;
    nrt::Vec<3> x{{1, 0, 0.5}};
    x[axis] = d.max[axis] + 0.25;
    EXPECT_EQ(nrt::confine(d, x), nrt::Confined::moved);
    EXPECT_DOUBLE_EQ(x[axis], d.min[axis] + 0.25) << "periodic wrap through max, axis " << axis;
    x[axis] = d.min[axis] - 0.25;
    nrt::confine(d, x);
    EXPECT_DOUBLE_EQ(x[axis], d.max[axis] - 0.25) << "periodic wrap through min, axis " << axis;
  }
  nrt::Vec<3> x{{2.5, 1.2, 0.5}};
  EXPECT_EQ(nrt::confine(dom, x), nrt::Confined::moved);
  EXPECT_DOUBLE_EQ(x[0], 0.5);
  EXPECT_DOUBLE_EQ(x[1], 0.8);  // 2*max - y
  nrt::Vec<3> y{{1, -1.3, 0.5}};
  nrt::confine(dom, y);
  EXPECT_DOUBLE_EQ(y[1], -0.7);  // 2*min - y
  nrt::Vec<3> z{{1, 0, 1.0}};
  EXPECT_EQ(nrt::confine(dom, z), nrt::Confined::removed);
  nrt::Vec<3> w{{1, 0, 0.999}};
  EXPECT_EQ(nrt::confine(dom, w), nrt::Confined::inside);
  nrt::Vec<3> far{{-7.25, 0, 0.5}};
  nrt::confine(dom, far);
  EXPECT_DOUBLE_EQ(far[0], 0.75);
}

TEST(State, MovedRemovesThroughCutoffKeepingOrder) {
  TestState<2> s;
  s.setup(make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                       {Boundary::periodic, Boundary::cutoff}));
  place<2>(s, {nrt::Vec<2>{{0.1, 0.5}}, nrt::Vec<2>{{0.2, 1.5}}, nrt::Vec<2>{{1.3, 0.5}},
               nrt::Vec<2>{{0.4, -0.1}}, nrt::Vec<2>{{0.5, 0.9}}});
  s.moved();
  ASSERT_EQ(s.n, 3);
  EXPECT_EQ(s.removed, 2);
  EXPECT_EQ(s.p.id[0], 0);
  EXPECT_EQ(s.p.id[1], 2);
  EXPECT_EQ(s.p.id[2], 4);
  EXPECT_EQ(s.p.tag[1], 20.0);
  EXPECT_NEAR(s.p.r[1][0], 0.3, 1e-15);  // wrapped
  EXPECT_EQ(s.p.v[2], (nrt::Vec<2>{{401, 402}}));
  EXPECT_TRUE(s.stale);
}

TEST(State, SortIsStableAndIdentityWhenSorted) {
  TestState<1> s;
  s.setup(make_info<1>(nrt::Vec<1>{{0}}, nrt::Vec<1>{{1}}, 0.25, {Boundary::cutoff}));
  place<1>(s, {nrt::Vec<1>{{0.9}}, nrt::Vec<1>{{0.1}}, nrt::Vec<1>{{0.95}}, nrt::Vec<1>{{0.12}}});
  s.neighbours();
  EXPECT_EQ(s.p.id[0], 1);
  EXPECT_EQ(s.p.id[1], 3);
  EXPECT_EQ(s.p.id[2], 0);
  EXPECT_EQ(s.p.id[3], 2);
  EXPECT_FALSE(s.stale);
  s.stale = true;
  s.neighbours();
  EXPECT_EQ(s.grid().perm(), nullptr);  // already sorted: no permutation
}

TEST(State, PermuteInPlaceMovesEveryArrayLikeAGather) {
  TestState<3> s;
  s.setup(make_info<3>(nrt::Vec<3>{{0, 0, 0}}, nrt::Vec<3>{{1, 1, 1}}, 0.2,
                       {Boundary::cutoff, Boundary::cutoff, Boundary::cutoff}));
  const int n = 40000;  // above the parallel threshold
  std::vector<nrt::Vec<3>> pos(n, nrt::Vec<3>{{0.5, 0.5, 0.5}});
  place<3>(s, pos);
  std::vector<int> perm(n);
  for (int k = 0; k < n; ++k) perm[k] = k;
  std::mt19937 gen(3u);
  // Fixed points, 2-cycles and long cycles: shuffle only some blocks.
  std::shuffle(perm.begin() + 100, perm.begin() + 20000, gen);
  std::swap(perm[20001], perm[20002]);
  s.permute_arrays(perm.data(), n);
  for (int k = 0; k < n; ++k) {
    const int old = perm[k];
    ASSERT_EQ(s.p.id[k], old);
    EXPECT_EQ(s.p.gid[k], old % 3);
    EXPECT_EQ(s.p.tag[k], 10.0 * old);
    EXPECT_EQ(s.p.v[k][2], 100.0 * old + 3);
    EXPECT_EQ(s.p.A[k](1, 2), 1000.0 * old + 13);
  }
}

TEST(State, ResortsAfterMovesWithTheNeighboursOfBruteForce) {
  // Rebuilds after moves (new order, ghost lists and cell ranges rebuilt in place) and after a
  // move within the cells (ranges kept), against brute force every time.
  const Boundary b[3] = {Boundary::periodic, Boundary::symmetric, Boundary::cutoff};
  const nrt::Vec<3> lo{{0, 0, 0}}, hi{{1.0, 1.1, 0.9}};
  TestState<3> s;
  s.setup(make_info<3>(lo, hi, 0.2, b));
  std::mt19937 gen(21u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<nrt::Vec<3>> pos(300);
  for (auto& x : pos) x = nrt::Vec<3>{{u(gen) * 0.999, u(gen) * 1.099, u(gen) * 0.899}};
  place<3>(s, pos);
  for (int round = 0; round < 4; ++round) {
    const auto& nb = s.neighbours();
    std::vector<nrt::Vec<3>> by_id(s.n);
    for (int i = 0; i < s.n; ++i) by_id[s.p.id[i]] = s.p.r[i];
    const auto expected = brute<3>(s.info().domain, by_id, 0.2);
    for (int i = 0; i < s.n; ++i) {
      std::vector<long> got;
      nb.for_each_candidate(i, [&](int j) {
        const double d = nrt::norm(s.p.r[j] - s.p.r[i]);
        if (d > 0 && d < 0.2) got.push_back(static_cast<long>(s.p.id[j]));
      });
      std::sort(got.begin(), got.end());
      std::vector<long> want;
      for (const auto& e : expected[s.p.id[i]]) want.push_back(e.first);
      std::sort(want.begin(), want.end());
      ASSERT_EQ(got, want) << "round " << round << " id " << s.p.id[i];
      EXPECT_EQ(s.p.tag[i], 10.0 * s.p.id[i]);
      if (i > 0) {
        EXPECT_LE(nb.cell_of(i - 1), nb.cell_of(i));
      }
    }
    const double step = round == 2 ? 1e-9 : 0.15;  // round 2: nobody changes cell
    for (int i = 0; i < s.n; ++i)
      for (int a = 0; a < 3; ++a) {
        const double x = s.p.r[i][a] + step * (u(gen) - 0.5);
        s.p.r[i][a] = std::min(std::max(x, lo[a] + 1e-6), hi[a] - 1e-6);
      }
    s.moved();
  }
}

TEST(State, LatticeCountsAndPositions) {
  TestState<2> s;
  s.setup(make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                       {Boundary::cutoff, Boundary::cutoff}));
  const nrt::Range a =
      s.add_lattice(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{0.3, 0.2}}, nrt::Vec<2>{{0.1, 0.1}}, 4);
  const nrt::Range b =
      s.add_lattice(nrt::Vec<2>{{0.5, 0.5}}, nrt::Vec<2>{{0.25, 0.1}}, nrt::Vec<2>::splat(0.1), 1);
  EXPECT_EQ(a.begin, 0);
  EXPECT_EQ(a.end, 6);  // floor(0.3/0.1 + 1e-9) = 3 by 2
  EXPECT_EQ(b.begin, 6);
  EXPECT_EQ(b.end, 8);  // 2 by 1
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.p.r[0][0], 0.05);
  EXPECT_DOUBLE_EQ(s.p.r[1][0], 0.15);  // x fastest
  EXPECT_DOUBLE_EQ(s.p.r[3][1], 0.15);
  EXPECT_EQ(s.p.gid[5], 4);
  EXPECT_EQ(s.p.gid[6], 1);
  EXPECT_EQ(s.p.id[7], 7);
  EXPECT_TRUE(b.contains(7));
  EXPECT_FALSE(b.contains(5));
}

TEST(State, FiniteChecksNameFieldAndParticle) {
  TestState<2> s;
  s.setup(make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                       {Boundary::cutoff, Boundary::cutoff}));
  place<2>(s, {nrt::Vec<2>{{0.1, 0.1}}, nrt::Vec<2>{{0.2, 0.2}}, nrt::Vec<2>{{0.3, 0.3}}});
  EXPECT_TRUE(s.finite(s.p.v, "equation 'x'", "v"));
  s.p.v[2][1] = std::log(-1.0);
  s.p.v[1][0] = 1.0 / 0.0 * (s.p.v[1][0] > 0 ? 1 : -1);
  EXPECT_FALSE(s.finite(s.p.v, "equation 'kick' (c.ntl:3)", "v"));
  EXPECT_NE(s.error().find("equation 'kick' (c.ntl:3)"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("field 'v'"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("particle id 1"), std::string::npos) << s.error();
  s.clear_error();
  s.g.dt = -1;
  EXPECT_FALSE(s.positive_dt("equation 'dt'"));
  EXPECT_NE(s.error().find("dt = -1"), std::string::npos) << s.error();
}

TEST(State, PointsAndSnapshotSets) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(NAUT_BINARY_DIR) / "tests" / "runtime" / "sets_work";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "pts.xyz") << "# two points\n0.25 0.5\n0.75 0.5\n";
  TestState<2> s;
  auto info = make_info<2>(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{1, 1}}, 0.2,
                           {Boundary::cutoff, Boundary::cutoff});
  const std::string base = dir.string();
  info.source_dir = base.c_str();
  s.setup(info);
  s.add_lattice(nrt::Vec<2>{{0, 0}}, nrt::Vec<2>{{0.2, 0.1}}, nrt::Vec<2>::splat(0.1), 0);
  const nrt::Range pts = s.add_points("pts.xyz", 7);
  ASSERT_FALSE(s.has_error()) << s.error();
  EXPECT_EQ(pts.begin, 2);
  EXPECT_EQ(pts.end, 4);
  EXPECT_EQ(s.p.r[3], (nrt::Vec<2>{{0.75, 0.5}}));
  EXPECT_EQ(s.p.gid[2], 7);
  EXPECT_EQ(s.p.id[3], 3);
  // A snapshot of ours: positions, gids and the fields it has, by name.
  for (int i = 0; i < s.n; ++i) {
    s.p.v[i] = nrt::Vec<2>{{1.0 * i, -1.0 * i}};
    s.p.tag[i] = 5.0 + i;
  }
  nrt::io::SnapshotView v;
  v.dim = 2;
  v.n = 4;
  v.r = &s.p.r[0][0];
  v.id = s.p.id.data();
  v.gid = s.p.gid.data();
  v.fields.push_back({"v", 3, 2, &s.p.v[0][0]});
  v.fields.push_back({"tag", 1, 1, s.p.tag.data()});
  ASSERT_FALSE(nrt::io::write_vtk((dir / "snap.vtk").string(), v, true).has_value());
  TestState<2> t;
  t.setup(info);
  const nrt::Range snap = t.add_snapshot("snap.vtk", -1);
  ASSERT_FALSE(t.has_error()) << t.error();
  EXPECT_EQ(snap.end, 4);
  EXPECT_TRUE(snap.loaded("v"));
  EXPECT_TRUE(snap.loaded("tag"));
  EXPECT_FALSE(snap.loaded("w"));
  EXPECT_EQ(t.p.v[3], (nrt::Vec<2>{{3, -3}}));
  EXPECT_EQ(t.p.tag[2], 7.0);
  EXPECT_EQ(t.p.gid[2], 7);  // the file's gid (gid < 0)
  EXPECT_EQ(t.p.r[1], s.p.r[1]);
  const nrt::Range again = t.add_snapshot("snap.vtk", 2);
  EXPECT_EQ(t.p.gid[again.begin + 2], 2);
  EXPECT_EQ(t.p.id[again.begin], 4);  // ids continue in creation order
  // Errors are set-up errors naming the file.
  t.add_points("missing.xyz", 0);
  ASSERT_TRUE(t.has_error());
  EXPECT_NE(t.error().find("missing.xyz"), std::string::npos) << t.error();
  TestState<3> u;
  u.setup(make_info<3>(nrt::Vec<3>{}, nrt::Vec<3>::splat(1), 0.2,
                       {Boundary::cutoff, Boundary::cutoff, Boundary::cutoff}));
  u.source_dir = base;
  u.add_snapshot("snap.vtk", 0);
  EXPECT_NE(u.error().find("2-D snapshot in a 3-D case"), std::string::npos) << u.error();
}

TEST(State, ParamOverrides) {
  TestState<1> s;
  s.overrides.push_back({"k", 3.5, false});
  EXPECT_EQ(s.param("k", 1.0), 3.5);
  EXPECT_EQ(s.param("m", 2.0), 2.0);
  EXPECT_TRUE(s.overrides[0].used);
  ASSERT_EQ(s.params.size(), 2u);
  EXPECT_TRUE(s.params[0].overridden);
  EXPECT_FALSE(s.params[1].overridden);
}

}  // namespace
