// The cell-list rebuild after a few particles moved (nrt::Neighbours: the order merged from the
// movers, the permutation of the displaced range only, cell ranges set again only between the
// cells the movers left and entered, ghosts kept unless a boundary-layer particle moved or was
// displaced) gives exactly what a full rebuild of the same state gives: the same arrays (every
// field, every bit), the same cells, cell ranges and ghosts, for periodic, symmetric and cut-off
// axes in 1, 2 and 3-D.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "nrt/case.hpp"

namespace {

using nrt::Boundary;

template <int D>
struct RebuildCase {
  static constexpr int dim = D;
  struct Fields : nrt::Particles<D> {
    std::vector<double> tag;
    std::vector<nrt::Vec<D>> v;
    std::vector<nrt::Mat<D>> A;
    template <class F>
    void visit(F&& f) {
      f("tag", tag, nrt::FieldTraits{});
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
using RState = nrt::State<RebuildCase<D>>;

template <int D>
nrt::CaseInfo<D> info_for(const Boundary (&b)[D]) {
  nrt::CaseInfo<D> info;
  for (int a = 0; a < D; ++a) {
    info.domain.min[a] = -0.3 + 0.1 * a;
    info.domain.max[a] = info.domain.min[a] + 2.0 + 0.07 * a;  // not a multiple of the cell
    info.domain.boundary[a] = b[a];
  }
  info.domain.cell = nrt::Vec<D>::splat(0.23);
  return info;
}

/// A fresh state holding a copy of s's first n entries of every array (the state as it is
/// before s's rebuild), so that its first rebuild is a full one.
template <int D>
void copy_state(const RState<D>& s, RState<D>& f) {
  f.setup(s.info());
  const int n = s.n;
  f.resize_arrays(n);
  f.n = n;
  std::copy_n(s.p.r.begin(), n, f.p.r.begin());
  std::copy_n(s.p.id.begin(), n, f.p.id.begin());
  std::copy_n(s.p.gid.begin(), n, f.p.gid.begin());
  std::copy_n(s.p.tag.begin(), n, f.p.tag.begin());
  std::copy_n(s.p.v.begin(), n, f.p.v.begin());
  std::copy_n(s.p.A.begin(), n, f.p.A.begin());
  f.next_id = s.next_id;
  f.stale = true;
}

template <int D>
void expect_same(RState<D>& s, RState<D>& f, int round) {
  const auto& a = s.grid();
  const auto& b = f.grid();
  ASSERT_EQ(s.n, f.n) << "round " << round;
  ASSERT_EQ(a.n_ghost(), b.n_ghost()) << "round " << round;
  const int n = s.n, total = n + a.n_ghost();
  for (int i = 0; i < total; ++i) {
    ASSERT_EQ(s.p.r[i], f.p.r[i]) << "round " << round << " index " << i;
    ASSERT_EQ(s.p.id[i], f.p.id[i]) << "round " << round << " index " << i;
    ASSERT_EQ(s.p.gid[i], f.p.gid[i]) << "round " << round << " index " << i;
  }
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(s.p.tag[i], f.p.tag[i]) << "round " << round << " index " << i;
    ASSERT_EQ(s.p.v[i], f.p.v[i]) << "round " << round << " index " << i;
    ASSERT_EQ(s.p.A[i], f.p.A[i]) << "round " << round << " index " << i;
    ASSERT_EQ(a.cell_of(i), b.cell_of(i)) << "round " << round << " index " << i;
  }
  for (int g = 0; g < a.n_ghost(); ++g) {
    ASSERT_EQ(a.ghosts()[g].src, b.ghosts()[g].src) << "round " << round << " ghost " << g;
    ASSERT_EQ(a.ghosts()[g].mirror, b.ghosts()[g].mirror) << "round " << round << " ghost " << g;
  }
  for (int c = 0; c < a.cells_total(); ++c) {
    ASSERT_EQ(a.cell_begin(c), b.cell_begin(c)) << "round " << round << " cell " << c;
    ASSERT_EQ(a.cell_end(c), b.cell_end(c)) << "round " << round << " cell " << c;
  }
}

/// Rounds of moves (a few particles by up to about a cell, sometimes across a face, sometimes
/// most of them), each rebuild compared with a full rebuild of the same state. Returns the
/// sort statistics of the incremental state.
template <int D>
typename nrt::Neighbours<D>::SortStats run_rounds(const Boundary (&b)[D], unsigned seed, int n) {
  RState<D> s;
  s.setup(info_for<D>(b));
  const auto& dom = s.info().domain;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  s.resize_arrays(n);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) s.p.r[i][a] = dom.min[a] + u(gen) * (dom.max[a] - dom.min[a]);
    s.p.id[i] = i;
    s.p.gid[i] = i % 3;
    s.p.tag[i] = 10.0 * i;
    for (int a = 0; a < D; ++a) s.p.v[i][a] = 100.0 * i + a + 1;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) s.p.A[i](r, c) = 1000.0 * i + 10 * r + c + 1;
  }
  s.next_id = n;
  s.stale = true;
  for (int round = 0; round < 24; ++round) {
    RState<D> f;
    copy_state(s, f);
    s.neighbours();
    f.neighbours();
    expect_same(s, f, round);
    if (::testing::Test::HasFatalFailure()) return s.grid().sort_stats();
    // Round 5: nobody moves; round 9: nearly everybody (the full sort); else about 4 %.
    const double share = round == 5 ? 0.0 : round == 9 ? 0.9 : 0.04;
    for (int i = 0; i < s.n; ++i) {
      if (u(gen) >= share) continue;
      for (int a = 0; a < D; ++a) s.p.r[i][a] += 0.3 * (u(gen) - 0.5);
    }
    s.moved();  // wraps, reflects, removes through a cut-off face
  }
  return s.grid().sort_stats();
}

TEST(Rebuild, MergedEqualsFull1D) {
  const Boundary kinds[4][1] = {
      {Boundary::periodic}, {Boundary::symmetric}, {Boundary::cutoff}, {Boundary::periodic}};
  for (unsigned k = 0; k < 4; ++k) {
    const auto st = run_rounds<1>(kinds[k], 11u + k, 30);
    ASSERT_FALSE(HasFatalFailure()) << "boundary set " << k;
    EXPECT_GT(st.merged, 0) << "boundary set " << k;
    EXPECT_GT(st.full, 0) << "boundary set " << k;
  }
}

TEST(Rebuild, MergedEqualsFull2D) {
  const Boundary kinds[4][2] = {{Boundary::periodic, Boundary::periodic},
                                {Boundary::symmetric, Boundary::symmetric},
                                {Boundary::cutoff, Boundary::cutoff},
                                {Boundary::periodic, Boundary::symmetric}};
  for (unsigned k = 0; k < 4; ++k) {
    const auto st = run_rounds<2>(kinds[k], 21u + k, 150);
    ASSERT_FALSE(HasFatalFailure()) << "boundary set " << k;
    EXPECT_GT(st.merged, 0) << "boundary set " << k;
    EXPECT_GT(st.full, 0) << "boundary set " << k;
  }
}

TEST(Rebuild, MergedEqualsFull3D) {
  const Boundary kinds[4][3] = {{Boundary::periodic, Boundary::periodic, Boundary::periodic},
                                {Boundary::symmetric, Boundary::symmetric, Boundary::symmetric},
                                {Boundary::cutoff, Boundary::cutoff, Boundary::cutoff},
                                {Boundary::periodic, Boundary::symmetric, Boundary::cutoff}};
  for (unsigned k = 0; k < 4; ++k) {
    const auto st = run_rounds<3>(kinds[k], 31u + k, 500);
    ASSERT_FALSE(HasFatalFailure()) << "boundary set " << k;
    EXPECT_GT(st.merged, 0) << "boundary set " << k;
    EXPECT_GT(st.full, 0) << "boundary set " << k;
  }
}

TEST(Rebuild, InteriorMoveKeepsGhostsAndPermutesOnlyTheDisplacedRange) {
  // 2-D periodic, one particle per cell: one crosses between two interior cells past others.
  const Boundary b[2] = {Boundary::periodic, Boundary::periodic};
  RState<2> s;
  s.setup(info_for<2>(b));
  const double w = s.grid().cell_width(0), h = s.grid().cell_width(1);
  const auto& dom = s.info().domain;
  const int nx = s.grid().cells_per_axis(0), ny = s.grid().cells_per_axis(1);
  ASSERT_GE(nx, 8);
  ASSERT_GE(ny, 3);
  std::vector<nrt::Vec<2>> pos;
  for (int ky = 0; ky < ny; ++ky)
    for (int kx = 0; kx < nx; ++kx)
      pos.push_back(nrt::Vec<2>{{dom.min[0] + (kx + 0.5) * w, dom.min[1] + (ky + 0.5) * h}});
  const int n = static_cast<int>(pos.size());
  s.resize_arrays(n);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    s.p.r[i] = pos[i];
    s.p.id[i] = i;
    s.p.tag[i] = 10.0 * i;
  }
  s.stale = true;
  s.neighbours();
  const int ng = s.grid().n_ghost();
  ASSERT_GT(ng, 0);
  // The particle of a middle cell moves two cells along x, into the cell of index mid + 2: it
  // passes mid + 1 and lands before mid + 2 (stable: by old index); all three are interior.
  const int mid = (ny / 2) * nx + nx / 2;
  s.p.r[mid][0] += 2 * w;
  s.moved();
  RState<2> f;
  copy_state(s, f);
  s.neighbours();
  f.neighbours();
  expect_same(s, f, 0);
  EXPECT_FALSE(s.grid().ghosts_changed());
  EXPECT_EQ(s.grid().sort_stats().merged, 1);
  EXPECT_EQ(s.p.id[mid - 1], mid - 1);
  EXPECT_EQ(s.p.id[mid], mid + 1);
  EXPECT_EQ(s.p.id[mid + 1], mid);
  EXPECT_EQ(s.p.id[mid + 2], mid + 2);
  // Moving up one row displaces the end of its row and the start of the next (boundary-layer
  // cells, ghost sources): the ghosts are built again.
  s.p.r[mid + 1][1] += h;
  s.moved();
  copy_state(s, f);
  s.neighbours();
  f.neighbours();
  expect_same(s, f, 1);
  EXPECT_TRUE(s.grid().ghosts_changed());
  EXPECT_EQ(s.grid().sort_stats().merged, 2);
  EXPECT_EQ(s.grid().n_ghost(), ng);
  // A boundary-layer particle moving along its layer changes the ghosts.
  s.p.r[0][0] += 0.5 * w;  // (0, 0) stays in its cell: nothing changes
  s.p.r[1][1] += h;        // (1, 0) -> (1, 1): leaves the low y layer
  s.moved();
  copy_state(s, f);
  s.neighbours();
  f.neighbours();
  expect_same(s, f, 2);
  EXPECT_TRUE(s.grid().ghosts_changed());
  EXPECT_LT(s.grid().n_ghost(), ng);
}

TEST(Rebuild, PermuteRangeLeavesTheRestAlone) {
  RState<1> s;
  const Boundary b[1] = {Boundary::cutoff};
  s.setup(info_for<1>(b));
  s.resize_arrays(10);
  s.n = 10;
  for (int i = 0; i < 10; ++i) {
    s.p.id[i] = i;
    s.p.tag[i] = 10.0 * i;
  }
  const int perm[4] = {6, 3, 5, 4};  // new 3..6 <- old 6, 3, 5, 4
  s.permute_arrays(perm, 3, 7);
  const std::int64_t want[10] = {0, 1, 2, 6, 3, 5, 4, 7, 8, 9};
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(s.p.id[i], want[i]) << i;
    EXPECT_EQ(s.p.tag[i], 10.0 * want[i]) << i;
  }
  // A range longer than the gather's (in place by cycles).
  const int n = 9000, begin = 100, end = 8500;
  s.resize_arrays(n);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    s.p.id[i] = i;
    s.p.v[i][0] = 3.0 * i;
  }
  std::vector<int> big(end - begin);
  for (int k = begin; k < end; ++k) big[k - begin] = k;
  std::mt19937 gen(5u);
  std::shuffle(big.begin(), big.end(), gen);
  s.permute_arrays(big.data(), begin, end);
  for (int i = 0; i < n; ++i) {
    const int old = i >= begin && i < end ? big[i - begin] : i;
    ASSERT_EQ(s.p.id[i], old) << i;
    ASSERT_EQ(s.p.v[i][0], 3.0 * old) << i;
  }
}

}  // namespace
