// The Cahn–Hilliard example's Laplacian on its own point set: sph.L0 with the 2-D cubic spline
// (the paper's Wp32220), V = dx², support radius 2.1 dx, applied to spherical harmonics on the
// 2,758 points of examples/cahn_hilliard_sphere/points.xyz (a unit sphere in a 3-D box). The
// exact surface Laplacian of a degree-l harmonic f is -l(l+1) f (R = 1). If the discrete
// operator's scale were off (a wrong kernel dimension or normalisation, h vs R, a missing 2),
// the case's coarsening would run at the wrong speed; this checks the scale to 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

// One step of dt = 1 writes the Laplacians of four harmonics (l = 1, 2, 2, 3) at t = 1.
constexpr const char* probe_ntl = R"(dimensions 3
use sph
const dx    = 0.0675
const csize = dx * 2.1
const rho0  = 1000
const mass  = dx^2 * rho0
var dt = 1
domain {
  cell     = csize
  min      = [-15*csize, -15*csize, -15*csize]
  max      = [ 15*csize,  15*csize,  15*csize]
  boundary = periodic
}
particles surface = file("points.xyz")
field f1 = r.z
field f2 = r.x * r.y
field f3 = r.x^2 - r.y^2
field f4 = 5 * r.z^3 - 3 * r.z
field L1 = 0
field L2 = 0
field L3 = 0
field L4 = 0
step {
  laplacians: L1 = sph.L0(f1, mass, rho0, cubic_2d, csize)
              L2 = sph.L0(f2, mass, rho0, cubic_2d, csize)
              L3 = sph.L0(f3, mass, rho0, cubic_2d, csize)
              L4 = sph.L0(f4, mass, rho0, cubic_2d, csize)
}
run until t >= 1
output every 1 as vtk_binary
)";

struct Fit {
  double scale = NAN;     // least-squares s in L0 f ≈ s · (-l(l+1) f)
  double residual = NAN;  // |L0 f - s·exact| / |exact|
};

Fit fit(const nrt::io::Snapshot& s, const std::string& lap, int l,
        const std::function<double(double, double, double)>& f) {
  const nrt::io::Array* a = field(s, lap);
  if (a == nullptr) return {};
  double num = 0, den = 0;
  std::vector<double> exact(s.n);
  for (std::size_t k = 0; k < s.n; ++k) {
    const double* p = &s.r[3 * k];
    exact[k] = -l * (l + 1) * f(p[0], p[1], p[2]);
    num += a->data[k] * exact[k], den += exact[k] * exact[k];
  }
  Fit out{num / den, 0};
  double res = 0;
  for (std::size_t k = 0; k < s.n; ++k) res += std::pow(a->data[k] - out.scale * exact[k], 2);
  out.residual = std::sqrt(res / den);
  return out;
}

TEST(SphereOperators, CahnHilliardLaplacianHasTheSurfaceLaplaciansScale) {
  const fs::path dir = fresh_copy("cahn_hilliard_sphere", "sphere_laplacian");
  std::ofstream(dir / "probe.ntl") << probe_ntl;
  ASSERT_TRUE(compile(dir, "probe.ntl", "probe", "--no-native --opt 1"));
  const Result r = shell(dir, "./probe --quiet --threads 1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto files = outputs(dir / "probe_out");
  ASSERT_EQ(files.size(), 2u);
  const auto s = read(files.back());
  ASSERT_EQ(s.n, 2758u);
  ASSERT_NEAR(s.time, 1.0, 1e-12);
  struct Case {
    std::string lap;
    int l;
    std::function<double(double, double, double)> f;
  };
  const std::vector<Case> cases = {
      {"L1", 1, [](double, double, double z) { return z; }},
      {"L2", 2, [](double x, double y, double) { return x * y; }},
      {"L3", 2, [](double x, double y, double) { return x * x - y * y; }},
      {"L4", 3, [](double, double, double z) { return 5 * z * z * z - 3 * z; }}};
  for (const auto& c : cases) {
    const Fit ft = fit(s, c.lap, c.l, c.f);
    std::cout << c.lap << " (l = " << c.l << "): scale " << ft.scale << ", residual " << ft.residual
              << "\n";
    EXPECT_NEAR(ft.scale, 1.0, 0.02) << c.lap << ": L0 f vs -l(l+1) f";
    EXPECT_LT(ft.residual, 0.1) << c.lap << ": the point-to-point scatter";
  }
}

}  // namespace
