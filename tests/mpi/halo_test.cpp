// Migration and halo exchange against the serial cell list and ghosts: every owned particle sees
// exactly the neighbours (ids, positions, mirrored / antisymmetric field values) the serial run
// sees, in an order that does not depend on the number of ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "test_case.hpp"

namespace {

using nrt::Boundary;
using nrt::mpi::Comm;

template <int D>
using Neighbour = std::tuple<std::int64_t, std::array<double, D>, std::array<double, D>, double>;

/// For each particle (by id): its neighbours within the cell size, sorted, and the ids in
/// visiting order.
template <int D, class S>
std::map<std::int64_t, std::pair<std::vector<Neighbour<D>>, std::vector<std::int64_t>>> collect(
    S& s, const nrt::Domain<D>& dom) {
  const auto& nb = s.neighbours();
  s.refresh(s.p.v);
  s.refresh(s.p.w, true);
  const double R = dom.cell[0];
  std::map<std::int64_t, std::pair<std::vector<Neighbour<D>>, std::vector<std::int64_t>>> out;
  for (int i = 0; i < s.n; ++i) {
    auto& [set, order] = out[s.p.id[i]];
    nb.for_each_candidate(i, [&](int j) {
      const auto d = s.p.r[j] - s.p.r[i];
      const double d2 = nrt::dot(d, d);
      if (!(d2 > 0.0 && d2 < R * R)) return;
      std::array<double, D> r{}, v{};
      for (int a = 0; a < D; ++a) r[a] = s.p.r[j][a], v[a] = s.p.v[j][a];
      set.emplace_back(s.p.id[j], r, v, s.p.w[j]);
      order.push_back(s.p.id[j]);
    });
    std::sort(set.begin(), set.end());
  }
  return out;
}

/// Runs the serial reference and the MPI state on `comm` through two shakes; compares.
template <int D>
void check(const Comm& comm, const nrt::Domain<D>& dom, double spacing) {
  using Case = mpitest::TestCase<D>;
  nrt::State<Case> ref;
  ref.setup(mpitest::info_of(dom));
  nrt::mpi::State<Case> s(comm);
  s.setup(mpitest::info_of(dom));
  mpitest::fill(ref, dom, spacing, 0.4);
  mpitest::fill(s, dom, spacing, 0.4);
  EXPECT_EQ(s.total(), ref.n);
  for (std::uint64_t round = 0; round < 3; ++round) {
    if (round > 0) {
      mpitest::shake(ref, dom, 1.5, round);
      mpitest::shake(s, dom, 1.5, round);
    }
    const auto want = collect<D>(ref, dom);
    const auto got = collect<D>(s, dom);
    std::int64_t owned = 0, mismatches = 0;
    for (const auto& [id, entry] : got) {
      ++owned;
      const auto it = want.find(id);
      if (it == want.end() || it->second.first != entry.first) ++mismatches;
    }
    EXPECT_EQ(nrt::mpi::sum_i64(comm, owned), ref.n) << "round " << round;
    EXPECT_EQ(nrt::mpi::sum_i64(comm, mismatches), 0) << "round " << round;
    for (int i = 0; i < s.n; ++i) {  // fields travelled with their particles
      EXPECT_EQ(s.p.v[i][0], mpitest::v_of<D>(s.p.id[i])[0]);
      EXPECT_EQ(s.p.w[i], 1.0 + static_cast<double>(s.p.id[i]));
    }
    // The visiting order is the same on one rank: compare with this rank's particles alone.
    nrt::mpi::State<Case> one(Comm{MPI_COMM_SELF, 0, 1});
    one.setup(mpitest::info_of(dom));
    mpitest::fill(one, dom, spacing, 0.4);
    for (std::uint64_t k = 1; k <= round; ++k) mpitest::shake(one, dom, 1.5, k);
    const auto single = collect<D>(one, dom);
    std::int64_t order_diff = 0;
    for (const auto& [id, entry] : got) order_diff += single.at(id).second != entry.second;
    EXPECT_EQ(order_diff, 0) << "round " << round;
  }
}

template <int D>
nrt::Domain<D> box(double len, double cell, std::array<Boundary, D> bc) {
  nrt::Domain<D> d;
  d.min = nrt::Vec<D>{};
  d.max = nrt::Vec<D>::splat(len);
  d.cell = nrt::Vec<D>::splat(cell);
  for (int a = 0; a < D; ++a) d.boundary[a] = bc[a];
  return d;
}

TEST(Halo, OneDimensionPeriodic) {
  check<1>(Comm::world(), box<1>(1.0, 0.1, {Boundary::periodic}), 0.013);
}

TEST(Halo, OneDimensionSymmetric) {
  check<1>(Comm::world(), box<1>(1.0, 0.1, {Boundary::symmetric}), 0.013);
}

TEST(Halo, TwoDimensionsPeriodicSymmetric) {
  check<2>(Comm::world(), box<2>(0.2, 0.02, {Boundary::periodic, Boundary::symmetric}), 0.009);
}

TEST(Halo, TwoDimensionsCutoffPeriodic) {
  check<2>(Comm::world(), box<2>(0.2, 0.025, {Boundary::cutoff, Boundary::periodic}), 0.009);
}

TEST(Halo, ThreeDimensionsMixed) {
  check<3>(Comm::world(),
           box<3>(0.1, 0.02, {Boundary::symmetric, Boundary::periodic, Boundary::symmetric}),
           0.011);
}

TEST(Halo, ThreeDimensionsPeriodicFewCells) {
  // 3 cells per axis: a rank's padding wraps onto its own cells and onto the same neighbour twice.
  check<3>(Comm::world(),
           box<3>(0.09, 0.03, {Boundary::periodic, Boundary::periodic, Boundary::periodic}), 0.012);
}

}  // namespace

namespace {

TEST(Halo, CandidatesAreTheCellLoopsNeighboursWithinReachInOrder) {
  using Case = mpitest::TestCase<3>;
  const auto dom = box<3>(0.1, 0.02, {Boundary::periodic, Boundary::symmetric, Boundary::cutoff});
  nrt::mpi::State<Case> s(Comm::world());
  s.setup(mpitest::info_of(dom));
  mpitest::fill(s, dom, 0.006, 0.4);  // 16^3 particles
  const auto& nb = s.neighbours();
  const double reach2 = 0.02 * 0.02;  // the cell size: ~155 hits, more than one buffer
  std::int64_t found = 0;
  for (int i = 0; i < s.n; ++i) {
    std::vector<int> want, got;
    nb.for_each_candidate(i, [&](int j) {
      const auto d = s.p.r[j] - s.p.r[i];
      if (nrt::dot(d, d) < reach2) want.push_back(j);
    });
    nrt::mpi::Candidates<3> cand(nb, i);
    int hit[nrt::mpi::Candidates<3>::capacity];
    for (int nh; (nh = cand.next(s.p.r.data(), s.p.r[i], reach2, hit)) > 0;)
      got.insert(got.end(), hit, hit + nh);
    ASSERT_EQ(got, want) << "particle id " << s.p.id[i];
    found += static_cast<std::int64_t>(got.size());
  }
  EXPECT_GT(nrt::mpi::sum_i64(Comm::world(), found), 0);
}

}  // namespace
