// gravity, sfm, dvm and md of lib/ against analytic answers; Newton's third law for every
// pair force; a pair interaction defined in a case file (and a module beside it), end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "case_runner.hpp"

namespace naut::schemes {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(Gravity, TwoBodyOrbitHasKeplersPeriodAndKeepsItsEnergy) {
  CaseRun run = run_case("two_body");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  const double T0 = 2 * pi / std::sqrt(2.0);
  // Tc: the step where rel.y crosses zero upwards, interpolated linearly within the step;
  // leapfrog with dt = T0/20000: period to 1e-5
  std::cout << "[measured] two-body period " << s.global("Tc") << " (Kepler " << T0
            << "), max |E + 0.5| " << s.global("Eerr") << "\n";
  EXPECT_NEAR(s.global("Tc"), T0, 1e-5 * T0);
  // E = -G m²/(2a) = -0.5 at every step: leapfrog's bounded O(dt²) error, below 1e-5
  EXPECT_LT(s.global("Eerr"), 1e-5);
  EXPECT_NEAR(s.global("E"), -0.5, 1e-5);
}

TEST(Dvm, CorotatingVorticesTurnCounterclockwiseWithTheirPeriod) {
  CaseRun run = run_case("vortex_corotating");
  ASSERT_TRUE(run.ok);
  const double T0 = 2 * pi * pi;
  // a quarter period: the pair has turned by +90°, rel = (1, 0) → (0, 1) (sign convention)
  const Snapshot q = run.at(1);
  ASSERT_NEAR(q.time, T0 / 4, 1e-9);
  EXPECT_NEAR(q.global("rel", 0), 0.0, 1e-4);
  EXPECT_NEAR(q.global("rel", 1), 1.0, 1e-4);
  // midpoint rule, dt = T0/4000: period to 1e-5, separation kept to 1e-6
  const Snapshot last = run.last();
  std::cout << "[measured] co-rotating vortices: period " << last.global("Tc") << " (2π² = " << T0
            << "), rel at T0/4 = (" << q.global("rel", 0) << ", " << q.global("rel", 1)
            << "), drift " << last.global("drift") << "\n";
  EXPECT_NEAR(last.global("Tc"), T0, 1e-5 * T0);
  EXPECT_LT(last.global("drift"), 1e-6);
}

TEST(Sfm, PedestrianRelaxesToItsDesiredSpeed) {
  CaseRun run = run_case("sfm_relax");
  ASSERT_TRUE(run.ok);
  const double v0 = 1.5, tau = 0.5, dt = 1e-3;
  for (std::size_t k = 1; k < run.outputs.size(); ++k) {
    const Snapshot s = run.at(k);
    const Array &v = s.field("v"), &gid = s.field("gid");
    for (std::size_t p = 0; p < s.size(); ++p) {
      if (gid.at(p) != 0) continue;
      const double n = std::round(s.time / dt);
      // explicit Euler of v' = (v0 - v)/τ exactly: v_n = v0 (1 - (1 - dt/τ)^n), to rounding
      EXPECT_NEAR(v.at(p, 0), v0 * (1 - std::pow(1 - dt / tau, n)), 1e-9) << "t = " << s.time;
      // and the ODE's solution v0 (1 - e^(-t/τ)) to O(dt/τ) = 0.2 %
      EXPECT_NEAR(v.at(p, 0), v0 * (1 - std::exp(-s.time / tau)), 2e-3 * v0) << "t = " << s.time;
      EXPECT_NEAR(v.at(p, 1), 0.0, 1e-12);
    }
  }
  // after 10 τ the walker moves at its desired speed (e^-10 = 4.5e-5)
  const Snapshot end = run.last();
  for (std::size_t p = 0; p < end.size(); ++p)
    if (end.field("gid").at(p) == 0) {
      EXPECT_NEAR(end.field("v").at(p, 0), v0, 1e-4);
    }
}

TEST(Sfm, RepulsionOfOverlappingBodiesFollowsTheFormula) {
  CaseRun run = run_case("sfm_relax");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.at(1);
  const Array &a = s.field("a"), &gid = s.field("gid");
  // left (i, gid 1): A 10, B 0.2, m 60; right (gid 2): A 20, B 0.3, m 80; c̄ = 0.2; k = 1000;
  // overlap 0.6 - 0.5 = 0.1; n_ij points from i to j; the plus term is zero (desired speed 0)
  const double left = -(10 * std::exp(0.1 / 0.2) + 1000 * 0.1 - 0.2) / 60;
  const double right = (20 * std::exp(0.1 / 0.3) + 1000 * 0.1 - 0.2) / 80;
  int seen = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (gid.at(p) == 1) {
      EXPECT_NEAR(a.at(p, 0), left, 1e-12 * std::abs(left));
      ++seen;
    }
    if (gid.at(p) == 2) {
      EXPECT_NEAR(a.at(p, 0), right, 1e-12 * std::abs(right));
      ++seen;
    }
    if (gid.at(p) != 0) {
      EXPECT_NEAR(a.at(p, 1), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(seen, 2);
}

TEST(Md, LennardJonesForceIsMinusTheDerivativeOfThePotential) {
  CaseRun run = run_case("lj_pairs");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  const double eps = 1.5, sigma = 0.9, rc = 2.5;
  auto U = [&](double d) {
    const double s6 = std::pow(sigma / d, 6);
    return 4 * eps * (s6 * s6 - s6);
  };
  const Array &F = s.field("F"), &phi = s.field("phi");
  int pairs = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (s.x(p, 0) >= 0) continue;  // the left atom of each pair
    const double d = -2 * s.x(p, 0);
    const double h = 1e-6, dU = (U(d + h) - U(d - h)) / (2 * h);  // error ~ h² U''' ≈ 1e-8 dU
    // the force on the left atom is -dU/dx_left = +dU/dd along x
    const double expect = d < rc ? dU : 0.0;
    EXPECT_NEAR(F.at(p, 0), expect, 1e-6 * std::abs(expect) + 1e-9) << "d = " << d;
    EXPECT_NEAR(F.at(p, 1), 0.0, 1e-12);
    EXPECT_NEAR(phi.at(p), d < rc ? U(d) : 0.0, 1e-12 * (1 + std::abs(U(d)))) << "d = " << d;
    ++pairs;
  }
  EXPECT_EQ(pairs, 12);
}

TEST(Newton3, EveryPairForceSumsToZero) {
  CaseRun run = run_case("newton3");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  for (const char* f : {"nbody", "soft", "md", "sfm", "sph"}) {
    const double A = s.global(std::string("A_") + f);
    std::cout << "[measured] Newton 3, " << f << ": |sum F| / sum |F| = "
              << std::hypot(s.global(std::string("S_") + f, 0), s.global(std::string("S_") + f, 1),
                            s.global(std::string("S_") + f, 2)) /
                     A
              << "\n";
    EXPECT_GT(A, 0.0) << f;
    for (int c = 0; c < 3; ++c)  // rounding of ~1000 terms per particle
      EXPECT_NEAR(s.global(std::string("S_") + f, c), 0.0, 1e-11 * A) << f << "[" << c << "]";
  }
}

TEST(UserPair, APairDefinedInTheCaseRunsEndToEnd) {
  CaseRun run = run_case("user_pair");
  ASSERT_TRUE(run.ok);
  const double w = std::sqrt(8.0);
  ASSERT_GT(run.outputs.size(), 50u);
  for (std::size_t k = 1; k < run.outputs.size(); ++k) {
    const Snapshot s = run.at(k);
    // leapfrog, ω dt = 2.8e-3: phase error ≈ (ω dt)² ω t / 24 < 1e-5 over 3 s
    EXPECT_NEAR(s.global("sep"), 1 + 0.2 * std::cos(w * s.time), 1e-4) << "t = " << s.time;
    EXPECT_NEAR(s.global("E"), 0.08, 1e-5) << "t = " << s.time;
  }
}

}  // namespace
}  // namespace naut::schemes
