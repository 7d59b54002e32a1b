// Recursive coordinate bisection: the boxes tile the grid, owners agree with boxes, the cut
// follows the particles, and it does not depend on which rank holds which particle.
#include <gtest/gtest.h>

#include "test_case.hpp"

namespace {

using nrt::mpi::Comm;
using nrt::mpi::Decomposition;

template <int D>
nrt::Domain<D> unit_box(int cells) {
  nrt::Domain<D> d;
  d.max = nrt::Vec<D>::splat(1.0);
  d.cell = nrt::Vec<D>::splat(1.0 / cells);
  return d;
}

template <int D>
void expect_tiling(const Decomposition<D>& dec) {
  int total = 1;
  for (int a = 0; a < D; ++a) total *= dec.cells(a);
  for (int q = 0; q < total; ++q) {
    int k[D], rest = q;
    for (int a = 0; a < D; ++a) k[a] = rest % dec.cells(a), rest /= dec.cells(a);
    int holders = 0;
    for (int r = 0; r < dec.comm().size; ++r) holders += dec.box(r).contains(k) ? 1 : 0;
    ASSERT_EQ(holders, 1);
    ASSERT_TRUE(dec.box(dec.owner(k)).contains(k));
  }
}

/// Particles crowded into the lower-left corner: x = y = u^3.
template <int D>
std::vector<nrt::Vec<D>> crowd(std::int64_t first, std::int64_t last) {
  std::vector<nrt::Vec<D>> r;
  for (std::int64_t i = first; i < last; ++i) {
    nrt::Vec<D> x{};
    for (int a = 0; a < D; ++a) x[a] = std::pow(mpitest::hash01(i, a), 3.0);
    r.push_back(x);
  }
  return r;
}

template <int D>
void check_balance(int cells, std::int64_t total) {
  const Comm c = Comm::world();
  Decomposition<D> dec;
  dec.setup(c, unit_box<D>(cells));
  expect_tiling(dec);
  const auto mine = crowd<D>(total * c.rank / c.size, total * (c.rank + 1) / c.size);
  dec.balance(mine.data(), static_cast<int>(mine.size()));
  expect_tiling(dec);
  // Counts per box (every rank counts every particle: the set is small).
  const auto all = crowd<D>(0, total);
  std::vector<std::int64_t> count(static_cast<std::size_t>(c.size), 0);
  for (const auto& x : all) ++count[dec.owner_of(x)];
  for (int r = 0; r < c.size; ++r)
    EXPECT_LE(count[r], 1.35 * total / c.size) << "rank " << r << " of " << c.size;
  // The same particles held differently (all on the last rank) give the same cut.
  Decomposition<D> other;
  other.setup(c, unit_box<D>(cells));
  const auto held = c.rank == c.size - 1 ? all : std::vector<nrt::Vec<D>>{};
  other.balance(held.data(), static_cast<int>(held.size()));
  for (int r = 0; r < c.size; ++r)
    for (int a = 0; a < D; ++a) {
      EXPECT_EQ(other.box(r).lo[a], dec.box(r).lo[a]);
      EXPECT_EQ(other.box(r).hi[a], dec.box(r).hi[a]);
    }
}

TEST(Decomposition, OneDimension) {
  check_balance<1>(200, 6000);
}
TEST(Decomposition, TwoDimensions) {
  check_balance<2>(60, 8000);
}
TEST(Decomposition, ThreeDimensions) {
  check_balance<3>(24, 8000);
}

TEST(Decomposition, OwnerUsesTheSerialCellFormula) {
  const Comm c = Comm::world();
  Decomposition<2> dec;
  nrt::Domain<2> d;
  d.min = nrt::Vec<2>{{-1.0, 0.0}};
  d.max = nrt::Vec<2>{{1.0, 0.3}};
  d.cell = nrt::Vec<2>::splat(0.07);  // 28 x 4 cells of width 2/28 and 0.075
  dec.setup(c, d);
  int k[2];
  dec.cell_coords(nrt::Vec<2>{{1.0, 0.3}}, k);  // the max face lands in the last cell
  EXPECT_EQ(k[0], 27);
  EXPECT_EQ(k[1], 3);
  dec.cell_coords(nrt::Vec<2>{{-1.0, 0.075}}, k);
  EXPECT_EQ(k[0], 0);
  EXPECT_EQ(k[1], 1);
  expect_tiling(dec);
}

}  // namespace

namespace {

TEST(Decomposition, StateRecutsWhenParticlesCrowd) {
  const Comm c = Comm::world();
  using Case = mpitest::TestCase<2>;
  const nrt::Domain<2> d = unit_box<2>(40);  // periodic on both axes
  nrt::mpi::State<Case> s(c);
  s.setup(mpitest::info_of(d));
  mpitest::fill(s, d, 0.02, 0.3);
  s.distribute();
  const std::int64_t total = s.total(), before = s.rebalances;
  for (int i = 0; i < s.n; ++i) s.p.r[i] = 0.25 * s.p.r[i];  // everyone into one corner
  s.moved();
  if (c.size > 1) {
    EXPECT_GT(s.rebalances, before);
  }
  EXPECT_EQ(s.total(), total);
  EXPECT_LE(static_cast<double>(nrt::mpi::max_i64(c, s.n)), 1.35 * total / c.size + 1);
  const auto& nb = s.neighbours();
  EXPECT_EQ(nb.n_real(), s.n);
}

}  // namespace
