// lib/dem.ntl: head-on collisions against integrating the contact law here, rolling on a
// frictional wall against the rigid-body answer v = 5/7 v0, and Newton's third law plus the
// balance of angular momentum on a random cloud (3-D and 2-D).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "case_runner.hpp"

namespace naut::schemes {
namespace {

constexpr double pi = 3.14159265358979323846;

/// Integrates m* δ'' = -k δ^(3/2) - α √(k m*) δ' δ^(1/4) from δ = 0, δ' = w0 (RK4, fine step)
/// until δ < 0 again; returns {restitution, contact time}.
std::pair<double, double> collide(double k, double ms, double alpha, double w0) {
  const double c = alpha * std::sqrt(k * ms);
  auto acc = [&](double x, double w) {
    const double xp = std::max(x, 0.0);
    return (-k * std::pow(xp, 1.5) - c * w * std::pow(xp, 0.25)) / ms;
  };
  double x = 0, w = w0, t = 0;
  const double h = 1e-9;
  while (true) {
    const double k1x = w, k1w = acc(x, w);
    const double k2x = w + h / 2 * k1w, k2w = acc(x + h / 2 * k1x, w + h / 2 * k1w);
    const double k3x = w + h / 2 * k2w, k3w = acc(x + h / 2 * k2x, w + h / 2 * k2w);
    const double k4x = w + h * k3w, k4w = acc(x + h * k3x, w + h * k3w);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double wn = w + h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (xn < 0) return {-(w + (wn - w) * x / (x - xn)) / w0, t + h * x / (x - xn)};
    x = xn, w = wn, t += h;
  }
}

double tsuji_alpha(double e) {  // the fit of lib/dem.ntl
  return -std::log(e) *
         (((((2.3136 * e - 7.0864) * e + 8.4911) * e - 5.1237) * e + 1.6738) * e + 0.44726);
}

TEST(Dem, HeadOnCollisionMatchesTheContactLaw) {
  CaseRun run = run_case("dem_collision");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  ASSERT_EQ(s.size(), 6u);
  const double R = 0.004, m = 7850 * 4.0 / 3.0 * pi * R * R * R, E = 2.06e6, nu = 0.33, v0 = 0.5;
  const double k = 4.0 / 3.0 * std::sqrt(R / 2) * E / (2 * (1 - nu * nu));
  const Array &v = s.field("v"), &gid = s.field("gid");
  for (int group = 0; group < 2; ++group) {
    double va = 0, vb = 0;
    for (std::size_t p = 0; p < s.size(); ++p) {
      if (static_cast<int>(gid.at(p)) != group) continue;
      (s.x(p, 0) < 0 ? va : vb) = v.at(p, 0);
    }
    const double alpha = group == 0 ? 1 / (8 * std::sqrt(2.0)) : tsuji_alpha(0.5);
    const auto [e_ref, tc_ref] = collide(k, m / 2, alpha, 2 * v0);
    const double e = (vb - va) / (2 * v0), tc = s.global(group == 0 ? "tc0" : "tc1");
    std::cout << "[measured] collision " << (group == 0 ? "dem.l" : "dem.hertz_e(e=0.5)")
              << ": e = " << e << " (contact law " << e_ref << "), contact time " << tc << " s ("
              << tc_ref << " s)\n";
    // tolerance: first-order (symplectic Euler) stepping with dt = 1e-6 s over a ~2.4 ms contact
    EXPECT_NEAR(e, e_ref, 5e-3 * e_ref) << "restitution, group " << group;
    EXPECT_NEAR(tc, tc_ref, 5e-3 * tc_ref + 2e-6) << "contact time, group " << group;
    // momentum is conserved in the collision (equal masses: va + vb = 0) to rounding
    EXPECT_NEAR(va + vb, 0.0, 1e-12);
    if (group == 0) {
      EXPECT_NEAR(e_ref, 0.8831, 1e-3);  // the original's damping (α = 1/(8√2))
    } else {
      EXPECT_NEAR(e, 0.5, 0.01);  // hertz_e honours the requested e (±2 %)
    }
  }
}

TEST(Dem, SpinningImpactSlidingThroughoutTransfersMuTimesTheNormalImpulse) {
  CaseRun run = run_case("dem_collision");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  const double R = 0.004, mu = 0.3, v0 = 0.5, w0 = 375;
  const Array &v = s.field("v"), &om = s.field("om"), &gid = s.field("gid");
  int seen = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (static_cast<int>(gid.at(p)) != 2) continue;
    ++seen;
    const double Jn =
        v0 - v.at(p, 0);  // normal impulse per unit mass (the partner is 1e6 × heavier)
    const double dvt = -v.at(p, 1), dw = om.at(p, 2) - w0;
    std::cout << "[measured] spinning impact: normal impulse/m = " << Jn
              << ", tangential loss/m = " << dvt << " (μ Jn = " << mu * Jn
              << "), ω_z R = " << dw * R << " (-5/2 μ Jn = " << -2.5 * mu * Jn << ")\n";
    EXPECT_GT(Jn, 1.5 * v0);  // it bounced (e ≈ 0.88)
    // sliding throughout (the contact point keeps slipping): Δv_t = -μ J_n/m along y and
    // Δω = -(R - δ/2) μ J_n/I ≈ -5/2 μ J_n/(m R); tolerance 2 % (the lever arm is shorter by
    // δ/2 ≈ 0.5 % of R, the normal turns by ~0.005 rad during the contact, the friction uses
    // max(-F_n, 0) while the normal impulse also counts the short attractive tail)
    EXPECT_NEAR(dvt, mu * Jn, 0.02 * mu * Jn);
    EXPECT_NEAR(dw * R, -2.5 * mu * Jn, 0.02 * 2.5 * mu * Jn);
    EXPECT_GT(v.at(p, 1) + R * om.at(p, 2), 0.0);  // still sliding at the end: the regime assumed
    EXPECT_NEAR(v.at(p, 2), 0.0, 1e-12);
  }
  EXPECT_EQ(seen, 1);
}

TEST(Dem, RollingResistanceDeceleratesARollingSphereAtFiveSeventhsMurG) {
  CaseRun run = run_case("dem_rolling_resistance");
  ASSERT_TRUE(run.ok);
  const double v0 = 0.5, mur = 0.05, g = 9.81, R = 0.004;
  for (std::size_t k = 1; k < run.outputs.size(); ++k) {
    const Snapshot s = run.at(k);
    const double expect = v0 - 5.0 / 7.0 * mur * g * s.time;
    std::cout << "[measured] rolling resistance: v(" << s.time << ") = " << s.field("v").at(0, 0)
              << " (expected " << expect << ")\n";
    // rigid rolling with a constant resisting couple; Coulomb-only friction chatters at ~μ g dt:
    // tolerance 1 % of v0
    EXPECT_NEAR(s.field("v").at(0, 0), expect, 0.01 * v0) << "t = " << s.time;
    EXPECT_NEAR(s.field("v").at(0, 0), R * s.field("om").at(0, 1), 2e-3 * v0);
  }
}

TEST(Dem, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  CaseRun run = run_case("dem_rolling");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  ASSERT_EQ(s.size(), 1u);
  const double R = 0.004, v0 = 0.5;
  const Array &v = s.field("v"), &om = s.field("om");
  // rigid-body answer 5/7 v0 (the overlap, 2e-5 R, shortens the lever arm negligibly);
  // tolerance 0.5 %
  std::cout << "[measured] 3-D rolling: v/v0 = " << v.at(0, 0) / v0 << " (5/7 = " << 5.0 / 7.0
            << "), slip " << v.at(0, 0) - R * om.at(0, 1) << " m/s\n";
  EXPECT_NEAR(v.at(0, 0), 5.0 / 7.0 * v0, 0.005 * v0);
  EXPECT_GT(om.at(0, 1), 0.0);  // rolling towards +x on a floor below: ω along +y
  // no slip at the contact point: Coulomb-only friction chatters by ~μ g dt, tolerance 2e-3 v0
  EXPECT_NEAR(v.at(0, 0), R * om.at(0, 1), 2e-3 * v0);
  EXPECT_NEAR(v.at(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(om.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(om.at(0, 2), 0.0, 1e-6);
  // it rests on the floor: z = R - δ, δ ≈ 2e-5 R
  EXPECT_NEAR(s.x(0, 2), R, 1e-3 * R);
}

TEST(Dem, SlidingDiscEndsRollingIn2D) {
  CaseRun run = run_case("dem_rolling2d");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  ASSERT_EQ(s.size(), 1u);
  const double R = 0.004, v0 = 0.5;
  const Array &v = s.field("v"), &om = s.field("om");
  std::cout << "[measured] 2-D rolling: v/v0 = " << v.at(0, 0) / v0 << ", slip "
            << v.at(0, 0) + R * om.at(0) << " m/s\n";
  EXPECT_NEAR(v.at(0, 0), 5.0 / 7.0 * v0, 0.005 * v0);
  EXPECT_LT(om.at(0), 0.0);  // clockwise when rolling towards +x on the floor y = 0
  EXPECT_NEAR(v.at(0, 0), -R * om.at(0), 2e-3 * v0);
}

void expect_balanced(const Snapshot& s, const std::string& sum, const std::string& scale,
                     int comps) {
  const double A = s.global(scale);
  for (int c = 0; c < comps; ++c)
    std::cout << "[measured] " << sum << "[" << c << "] / " << scale << " = "
              << s.global(sum, c) / A << "\n";
  EXPECT_GT(A, 0.0) << scale << ": no contact in the cloud";
  for (int c = 0; c < comps; ++c)  // rounding of a few hundred pair terms
    EXPECT_NEAR(s.global(sum, c), 0.0, 1e-12 * A) << sum << "[" << c << "]";
}

TEST(Dem, ForcesAndTorquesBalanceOnARandomCloud) {
  CaseRun run = run_case("dem_cloud");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  expect_balanced(s, "Fsum", "Fabs", 3);
  expect_balanced(s, "Lsum", "Labs", 3);
  expect_balanced(s, "F2sum", "Fabs", 3);
  expect_balanced(s, "L2sum", "Labs", 3);
  expect_balanced(s, "T3sum", "T3abs", 3);  // rolling resistance: pure couples
  // friction and torques are present (spins and velocities are random)
  const Array& T = s.field("T");
  double tmax = 0;
  for (std::size_t p = 0; p < s.size(); ++p) tmax = std::max(tmax, std::abs(T.at(p, 0)));
  EXPECT_GT(tmax, 0.0);
}

TEST(Dem, ForcesAndTorquesBalanceOnARandomCloudIn2D) {
  CaseRun run = run_case("dem_cloud2d");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  expect_balanced(s, "Fsum", "Fabs", 2);
  expect_balanced(s, "Lsum", "Labs", 1);
  expect_balanced(s, "T3sum", "T3abs", 1);
}

}  // namespace
}  // namespace naut::schemes
