// lib/sph.ntl against independent answers:
//  * every operator on a jittered periodic lattice with per-particle m, rho and R against the
//    same sum computed here directly from the output positions and fields (to rounding);
//  * interpolation and Laplacian of a sine (periodic) and of a quadratic (interior of a cut-off
//    box) at n = 16, 32, 64 with R = 4 dx: second order on a regular lattice; on a lattice
//    jittered by ±0.1 dx interpolation stops converging (order ≈ 0) and the Brookshaw
//    Laplacian's error grows as 1/h (order ≈ -1), the known inconsistency of both sums.
// (Kernel normalisation is tested by the runtime's own tests.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>

#include "case_runner.hpp"

namespace naut::schemes {
namespace {

constexpr double pi = 3.14159265358979323846;

// The cubic B-spline in 2-D with support radius R (nauticle-format.md, "Wp322d0").
double w_cubic(double d, double R) {
  const double h = R / 2, q = d / h, c = 10.0 / (7.0 * pi * h * h);
  if (q >= 2) return 0;
  return c * (q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q));
}
double dw_cubic(double d, double R) {
  const double h = R / 2, q = d / h, c = 10.0 / (7.0 * pi * h * h);
  if (q >= 2) return 0;
  return c / h * (q < 1 ? -3 * q + 2.25 * q * q : -0.75 * (2 - q) * (2 - q));
}

using V2 = std::array<double, 2>;
using M2 = std::array<double, 4>;  // row-major

struct Cloud {
  std::size_t n = 0;
  std::vector<V2> r, u;
  std::vector<M2> M;
  std::vector<double> m, rho, R, f, p;
};

Cloud cloud_of(const Snapshot& s) {
  Cloud c;
  c.n = s.size();
  const Array &u = s.field("u"), &M = s.field("M");
  for (std::size_t k = 0; k < c.n; ++k) {
    c.r.push_back({s.x(k, 0), s.x(k, 1)});
    c.u.push_back({u.at(k, 0), u.at(k, 1)});
    // a 2-D matrix is written as 9 components (3 × 3, row-major, zero-padded) or as 4
    if (M.comps == 9)
      c.M.push_back({M.at(k, 0), M.at(k, 1), M.at(k, 3), M.at(k, 4)});
    else
      c.M.push_back({M.at(k, 0), M.at(k, 1), M.at(k, 2), M.at(k, 3)});
    c.m.push_back(s.field("m").at(k));
    c.rho.push_back(s.field("rho").at(k));
    c.R.push_back(s.field("R").at(k));
    c.f.push_back(s.field("f").at(k));
    c.p.push_back(s.field("p").at(k));
  }
  return c;
}

/// Visits the neighbours j of i (minimum image in the unit periodic box) with
/// 0 < d < (R_i + R_j)/2: visit(j, rij, d, Rb).
void each_pair(const Cloud& c, std::size_t i,
               const std::function<void(std::size_t, V2, double, double)>& visit) {
  for (std::size_t j = 0; j < c.n; ++j) {
    V2 rij{c.r[j][0] - c.r[i][0], c.r[j][1] - c.r[i][1]};
    for (double& x : rij) x -= std::round(x);
    const double d = std::hypot(rij[0], rij[1]), Rb = 0.5 * (c.R[i] + c.R[j]);
    if (d > 0 && d < Rb) visit(j, rij, d, Rb);
  }
}

/// Compares component `comp` of an output array with the direct value, to rounding.
struct Checker {
  const Snapshot& s;
  void operator()(const std::string& name, std::size_t i, int comp, double expected, double scale) {
    const Array& a = s.field(name);
    const int stride = a.comps;
    ASSERT_LT(comp, stride) << name;
    const double got = a.v[i * static_cast<std::size_t>(stride) + static_cast<std::size_t>(comp)];
    // tolerance: rounding of sums of ~40 terms, relative to the operator's typical magnitude
    ASSERT_NEAR(got, expected, 1e-10 * scale) << name << "[" << comp << "] at particle " << i;
  }
};

int mat_index(int row, int col, int comps) {
  return comps == 9 ? 3 * row + col : 2 * row + col;
}

TEST(Sph, EveryOperatorMatchesADirectSum) {
  CaseRun run = run_case("sph_ops");
  ASSERT_TRUE(run.ok);
  const Snapshot s = run.last();
  const Cloud c = cloud_of(s);
  ASSERT_EQ(c.n, 400u);
  Checker check{s};
  const int mc = s.field("oIv").comps;
  const double dx = 0.05;
  for (std::size_t i = 0; i < c.n; ++i) {
    double S = c.m[i] / c.rho[i] * c.f[i] * w_cubic(0, c.R[i]);  // the self term
    double X = 0, I = 0, D = 0, D00 = 0, D01 = 0, D10 = 0, D11 = 0, L0 = 0, L1 = 0, L2 = 0, N = 1;
    V2 G{}, G00{}, G01{}, G10{}, G11{}, D00m{}, A{}, T{}, Sv{}, L0v{};
    Sv = {c.m[i] / c.rho[i] * c.u[i][0] * w_cubic(0, c.R[i]),
          c.m[i] / c.rho[i] * c.u[i][1] * w_cubic(0, c.R[i])};
    M2 Iv{}, G00v{};
    each_pair(c, i, [&](std::size_t j, V2 rij, double d, double Rb) {
      const double Vj = c.m[j] / c.rho[j], W = w_cubic(d, Rb), dW = dw_cubic(d, Rb);
      const V2 gW{-dW * rij[0] / d, -dW * rij[1] / d};  // ∇_i W
      const double df = c.f[j] - c.f[i];
      const V2 du{c.u[j][0] - c.u[i][0], c.u[j][1] - c.u[i][1]};
      S += Vj * c.f[j] * W;
      X += Vj * df * W;
      I += Vj * df * df * W;
      const double a11 = c.f[i] / (c.rho[i] * c.rho[i]) + c.f[j] / (c.rho[j] * c.rho[j]);
      for (int a = 0; a < 2; ++a) {
        G[a] += Vj * c.f[j] * gW[a];
        G00[a] += Vj * df * gW[a];
        G01[a] += c.m[j] / c.rho[i] * df * gW[a];
        G10[a] += Vj * (c.f[j] + c.f[i]) * gW[a];
        G11[a] += c.rho[i] * c.m[j] * a11 * gW[a];
        for (int b = 0; b < 2; ++b) {
          Iv[2 * a + b] += Vj * du[a] * du[b] * W;
          G00v[2 * a + b] += Vj * du[a] * gW[b];
          D00m[a] += Vj * (c.M[j][2 * a + b] - c.M[i][2 * a + b]) * gW[b];
        }
        Sv[a] += Vj * c.u[j][a] * W;
        L0v[a] += 2 * Vj * (c.u[i][a] - c.u[j][a]) * dW / d;
      }
      auto dot = [&](V2 x) { return x[0] * gW[0] + x[1] * gW[1]; };
      D += Vj * dot(c.u[j]);
      D00 += Vj * dot(du);
      D01 += c.m[j] / c.rho[i] * dot(du);
      D10 += Vj * dot({c.u[j][0] + c.u[i][0], c.u[j][1] + c.u[i][1]});
      const double ri2 = c.rho[i] * c.rho[i], rj2 = c.rho[j] * c.rho[j];
      D11 += c.rho[i] * c.m[j] *
             dot({c.u[i][0] / ri2 + c.u[j][0] / rj2, c.u[i][1] / ri2 + c.u[j][1] / rj2});
      L0 += 2 * Vj * (c.f[i] - c.f[j]) * dW / d;
      L1 += Vj * (c.rho[i] + c.rho[j]) * (c.f[i] - c.f[j]) * dW / d;
      L2 += 2 * Vj * c.f[j] * dW / d;
      const double vr = du[0] * rij[0] + du[1] * rij[1];
      for (int a = 0; a < 2; ++a) A[a] += Vj * std::min(vr, 0.0) / (d * d) * gW[a];
      const double fw = W / w_cubic(dx, Rb), f4 = fw * fw * fw * fw;
      const double pi_ = c.p[i], pj = c.p[j];
      const double Rij = pi_ > 0 && pj > 0
                             ? 0.01 * (pi_ / ri2 + pj / rj2)
                             : 0.2 * (std::max(-pi_, 0.0) / ri2 + std::max(-pj, 0.0) / rj2);
      for (int a = 0; a < 2; ++a) T[a] += c.rho[i] * c.m[j] * f4 * Rij * gW[a];
    });
    // neighbors(3 dx): every particle within 3 dx, itself included
    N = 0;
    for (std::size_t j = 0; j < c.n; ++j) {
      V2 rij{c.r[j][0] - c.r[i][0], c.r[j][1] - c.r[i][1]};
      for (double& x : rij) x -= std::round(x);
      if (std::hypot(rij[0], rij[1]) < 3 * dx) N += 1;
    }
    // scales: f ~ 1, ∇ ~ 2π/… so derivatives ~ 10, Laplacians ~ 100, p ~ 1000
    check("oS", i, 0, S, 1);
    check("oX", i, 0, X, 1);
    check("oI", i, 0, I, 1);
    check("oL0", i, 0, L0, 100);
    check("oL1", i, 0, L1, 100);
    check("oL2", i, 0, L2, 1e4);
    check("oD", i, 0, D, 10);
    check("oD00", i, 0, D00, 10);
    check("oD01", i, 0, D01, 10);
    check("oD10", i, 0, D10, 10);
    check("oD11", i, 0, D11, 10);
    check("oN", i, 0, N, 1);
    for (int a = 0; a < 2; ++a) {
      check("oG", i, a, G[a], 100);
      check("oG00", i, a, G00[a], 10);
      check("oG01", i, a, G01[a], 10);
      check("oG10", i, a, G10[a], 100);
      check("oG11", i, a, G11[a], 100);
      check("oD00m", i, a, D00m[a], 10);
      check("oSv", i, a, Sv[a], 1);
      check("oL0v", i, a, L0v[a], 100);
      check("oA", i, a, A[a], 100);
      check("oT", i, a, T[a], 1e4);
      for (int b = 0; b < 2; ++b) {
        check("oIv", i, mat_index(a, b, mc), Iv[2 * a + b], 1);
        check("oG00v", i, mat_index(a, b, mc), G00v[2 * a + b], 10);
      }
    }
    if (::testing::Test::HasFatalFailure()) return;
  }
}

/// RMS errors of interpolation and Laplacian of one run.
struct Errors {
  double interp = 0, lap = 0;
};

Errors sine_errors(int n, double jit) {
  CaseRun run =
      run_case("sph_sine", "--set n=" + std::to_string(n) + " --set jit=" + std::to_string(jit));
  Errors e;
  if (!run.ok) return e;
  const Snapshot s = run.last();
  const double k2 = 8 * pi * pi;  // ∇² sin(2πx) sin(2πy) = -8π² f
  const Array &f = s.field("f"), &S = s.field("s"), &L = s.field("lap");
  EXPECT_EQ(s.size(), static_cast<std::size_t>(n * n));
  for (std::size_t k = 0; k < s.size(); ++k) {
    e.interp += std::pow(S.at(k) - f.at(k), 2);
    e.lap += std::pow((L.at(k) + k2 * f.at(k)) / k2, 2);
  }
  e.interp = std::sqrt(e.interp / static_cast<double>(s.size()));
  e.lap = std::sqrt(e.lap / static_cast<double>(s.size()));
  return e;
}

Errors poly_errors(int n, double jit) {
  CaseRun run =
      run_case("sph_poly", "--set n=" + std::to_string(n) + " --set jit=" + std::to_string(jit));
  Errors e;
  if (!run.ok) return e;
  const Snapshot s = run.last();
  const Array &f = s.field("f"), &S = s.field("s"), &L = s.field("lap");
  const double margin = 4.0 / n + 1e-9;
  int count = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double x = s.x(k, 0), y = s.x(k, 1);
    if (x < margin || x > 1 - margin || y < margin || y > 1 - margin) continue;
    e.interp += std::pow(S.at(k) - f.at(k), 2);
    e.lap += std::pow((L.at(k) - 6) / 6, 2);
    ++count;
  }
  EXPECT_GT(count, 0);
  e.interp = std::sqrt(e.interp / count);
  e.lap = std::sqrt(e.lap / count);
  return e;
}

double order(double coarse, double fine) {
  return std::log2(coarse / fine);
}

void report(const char* what, const Errors& a, const Errors& b, const Errors& c) {
  std::cout << "[measured] " << what << ": RMS interpolation error " << a.interp << ", " << b.interp
            << ", " << c.interp << " (orders " << order(a.interp, b.interp) << ", "
            << order(b.interp, c.interp) << "); Laplacian " << a.lap << ", " << b.lap << ", "
            << c.lap << " (orders " << order(a.lap, b.lap) << ", " << order(b.lap, c.lap) << ")\n";
}

TEST(Sph, SineOnRegularLatticeConvergesAtSecondOrder) {
  const Errors e16 = sine_errors(16, 0), e32 = sine_errors(32, 0), e64 = sine_errors(64, 0);
  report("sine, regular, n = 16/32/64", e16, e32, e64);
  // measured independently (numpy, the same sums, RMS): orders 1.91/1.97 (S) and 1.90/1.84
  // (L0); tolerance: the observed order within ±0.3 of 2
  EXPECT_NEAR(order(e16.interp, e32.interp), 2.0, 0.3);
  EXPECT_NEAR(order(e32.interp, e64.interp), 2.0, 0.3);
  EXPECT_NEAR(order(e16.lap, e32.lap), 2.0, 0.3);
  EXPECT_NEAR(order(e32.lap, e64.lap), 2.0, 0.3);
  // and the fine errors are small (numpy: RMS 0.61 % for S, absolute; 0.35 % for L0, relative to
  // 8π²): tolerance twice that
  EXPECT_LT(e64.interp, 0.012);
  EXPECT_LT(e64.lap, 0.008);
}

TEST(Sph, SineOnJitteredLatticeShowsTheKnownInconsistency) {
  const Errors e16 = sine_errors(16, 0.1), e32 = sine_errors(32, 0.1), e64 = sine_errors(64, 0.1);
  report("sine, jittered 0.1 dx, n = 16/32/64", e16, e32, e64);
  // interpolation: the quadrature error of the jittered points (∝ jitter, independent of h)
  // begins to take over: numpy gives orders 1.91 then 1.57 (regular: 1.97) and 0.81 % at
  // n = 64 (regular: 0.61 %): tolerance order below 1.8 and error below 1.2 %
  EXPECT_LT(order(e32.interp, e64.interp), 1.8);
  EXPECT_LT(e64.interp, 0.012);
  EXPECT_GT(e16.interp, 0.0);
  // Brookshaw Laplacian: the error grows as 1/h (order ≈ -1; numpy, RMS: 0.38 then -0.98):
  // tolerance order in [-1.6, -0.4] for the finer pair
  EXPECT_GT(order(e32.lap, e64.lap), -1.6);
  EXPECT_LT(order(e32.lap, e64.lap), -0.4);
}

TEST(Sph, QuadraticInteriorIsInterpolatedAtSecondOrderAndItsLaplacianIsExact) {
  const Errors e16 = poly_errors(16, 0), e32 = poly_errors(32, 0), e64 = poly_errors(64, 0);
  report("quadratic, regular, interior, n = 16/32/64", e16, e32, e64);
  // S(f) - f = (h²-moment) ∇²f: order 2 (numpy: 2.01, 2.06), tolerance ±0.3
  EXPECT_NEAR(order(e16.interp, e32.interp), 2.0, 0.3);
  EXPECT_NEAR(order(e32.interp, e64.interp), 2.0, 0.3);
  // L0 of a quadratic on a regular lattice: exact up to the lattice-sum constant of the kernel,
  // the same at every resolution (numpy: 9.0e-4 relative for R = 4 dx): below 2e-3, equal to 1 %
  EXPECT_LT(e64.lap, 2e-3);
  EXPECT_NEAR(e16.lap, e64.lap, 0.01 * e64.lap + 1e-12);
}

TEST(Sph, QuadraticOnJitteredLattice) {
  const Errors e16 = poly_errors(16, 0.1), e32 = poly_errors(32, 0.1), e64 = poly_errors(64, 0.1);
  report("quadratic, jittered 0.1 dx, interior, n = 16/32/64", e16, e32, e64);
  // interpolation plateaus (numpy: 1.7 % at both), the Laplacian error doubles per halving of h
  // (numpy: 0.36 → 0.67): tolerance order in [-1.5, -0.5]; interpolation error below 4 %
  EXPECT_LT(e64.interp, 0.04);
  EXPECT_LT(order(e32.interp, e64.interp), 1.0);
  EXPECT_GT(order(e32.lap, e64.lap), -1.5);
  EXPECT_LT(order(e32.lap, e64.lap), -0.5);
}

}  // namespace
}  // namespace naut::schemes
