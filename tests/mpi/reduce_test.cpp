// Exact reductions across ranks, NaN handling, dt agreement and the ring pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "nrt/mpi/reduce.hpp"

namespace {

using nrt::mpi::Comm;
using nrt::mpi::ExactSum;

/// A fixed global sequence of awkward values (wide exponent range, cancellation).
double value_of(std::int64_t i) {
  std::mt19937_64 g(static_cast<std::uint64_t>(i) * 7919u + 1u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale = std::ldexp(1.0, static_cast<int>(g() % 120) - 60);
  return u(g) * scale;
}

TEST(ExactSum, CancellationIsExact) {
  ExactSum s;
  s.add(1e100);
  s.add(1.0);
  s.add(-1e100);
  s.add(1e-300);
  EXPECT_EQ(s.value(), 1.0);
  ExactSum t;
  t.add(0.1);
  t.add(0.2);
  t.add(-0.3);
  // 0.1 + 0.2 - 0.3 in exact arithmetic on the three doubles: 2^-55 + tiny (not 5.55e-17 by luck)
  EXPECT_EQ(t.value(), (0.1 - 0.3) + 0.2);  // this ordering happens to be exact in double
}

TEST(ExactSum, OrderDoesNotMatter) {
  std::vector<double> v;
  for (int i = 0; i < 5000; ++i) v.push_back(value_of(i));
  ExactSum a, b;
  for (double x : v) a.add(x);
  std::reverse(v.begin(), v.end());
  std::shuffle(v.begin(), v.end(), std::mt19937(3));
  for (double x : v) b.add(x);
  EXPECT_EQ(a.value(), b.value());
  long double ld = 0;
  for (double x : v) ld += x;
  EXPECT_NEAR(a.value(), static_cast<double>(ld), 1e-15 * std::abs(a.value()) + 1e-30);
}

TEST(ExactSum, SubnormalsNegativesAndSpecials) {
  ExactSum s;
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (int i = 0; i < 6; ++i) s.add(tiny);
  s.add(-2 * tiny);
  EXPECT_EQ(s.value(), 4 * tiny);
  ExactSum n;
  n.add(-3.5);
  n.add(-0.25);
  EXPECT_EQ(n.value(), -3.75);
  ExactSum big;
  big.add(std::numeric_limits<double>::max());
  big.add(std::numeric_limits<double>::max());
  EXPECT_TRUE(std::isinf(big.value()));
  ExactSum nan;
  nan.add(1.0);
  nan.add(std::nan(""));
  EXPECT_TRUE(std::isnan(nan.value()));
  ExactSum inf;
  inf.add(std::numeric_limits<double>::infinity());
  inf.add(-std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(inf.value()));
}

TEST(Reduce, GlobalSumHasTheSameBitsOnAnyRankCount) {
  const Comm c = Comm::world();
  const std::int64_t total = 20000;
  std::vector<double> all(static_cast<std::size_t>(total));
  for (std::int64_t i = 0; i < total; ++i) all[i] = value_of(i);
  auto value_of = [&](std::int64_t i) { return all[static_cast<std::size_t>(i)]; };
  const std::int64_t first = total * c.rank / c.size, last = total * (c.rank + 1) / c.size;
  const int n = static_cast<int>(last - first);
  const double s = nrt::mpi::sum(c, n, [&](int i) { return value_of(first + i); });
  ExactSum ref;  // the whole sequence on one rank
  for (std::int64_t i = 0; i < total; ++i) ref.add(value_of(i));
  EXPECT_EQ(s, ref.value());
  const double m = nrt::mpi::mean(c, n, [&](int i) { return value_of(first + i); });
  EXPECT_EQ(m, ref.value() / static_cast<double>(total));
  const auto v = nrt::mpi::sum(c, n, [&](int i) {
    return nrt::Vec<2>{{value_of(first + i), 1.0}};
  });
  EXPECT_EQ(v[0], ref.value());
  EXPECT_EQ(v[1], static_cast<double>(total));
  double mx = -1e300, mn = 1e300;
  for (std::int64_t i = 0; i < total; ++i)
    mx = std::max(mx, value_of(i)), mn = std::min(mn, value_of(i));
  EXPECT_EQ(nrt::mpi::max(c, n, [&](int i) { return value_of(first + i); }), mx);
  EXPECT_EQ(nrt::mpi::min(c, n, [&](int i) { return value_of(first + i); }), mn);
}

TEST(Reduce, NanOnOneRankReachesAll) {
  const Comm c = Comm::world();
  const int bad = c.size - 1;
  const double x = c.rank == bad ? std::nan("") : 1.0;
  EXPECT_TRUE(std::isnan(nrt::mpi::max(c, 1, [&](int) { return x; })));
  EXPECT_TRUE(std::isnan(nrt::mpi::min(c, 1, [&](int) { return x; })));
  EXPECT_TRUE(std::isnan(nrt::mpi::sum(c, 1, [&](int) { return x; })));
  EXPECT_EQ(nrt::mpi::first_failure(c, c.rank != bad), bad);
  EXPECT_EQ(nrt::mpi::first_failure(c, true), -1);
  EXPECT_EQ(nrt::mpi::agree_dt(c, 1e-3 * (c.rank + 1)), 1e-3);
  EXPECT_EQ(nrt::mpi::min(c, 0, [&](int) { return 0.0; }), std::numeric_limits<double>::infinity());
}

TEST(Reduce, RingPassVisitsEveryBlockOnce) {
  const Comm c = Comm::world();
  const int n = 3 + c.rank;  // unequal blocks
  std::vector<nrt::Vec<2>> r(n);
  std::vector<double> m(n);
  for (int i = 0; i < n; ++i) {
    r[i] = nrt::Vec<2>{{double(c.rank), double(i)}};
    m[i] = c.rank * 100.0 + i;
  }
  std::vector<int> seen(static_cast<std::size_t>(c.size), 0);
  double mass = 0;
  nrt::mpi::ring_pass<2>(c, r.data(), m.data(), n, [&](const nrt::mpi::Block<2>& b) {
    ++seen[b.origin];
    EXPECT_EQ(b.own, b.origin == c.rank);
    EXPECT_EQ(b.count, 3 + b.origin);
    for (std::int64_t k = 0; k < b.count; ++k) {
      EXPECT_EQ(b.r[k][0], b.origin);
      EXPECT_EQ(b.m[k], b.origin * 100.0 + static_cast<double>(k));
      mass += b.m[k];
    }
  });
  double expect = 0;
  for (int p = 0; p < c.size; ++p)
    for (int i = 0; i < 3 + p; ++i) expect += p * 100.0 + i;
  EXPECT_EQ(mass, expect);
  for (int p = 0; p < c.size; ++p) EXPECT_EQ(seen[p], 1);
}

}  // namespace
