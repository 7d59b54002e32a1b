// bench/hand/dvm.cpp — hand-written baseline for examples/vortex_pair (lib/dvm.ntl dvm_all): two
// Gaussian vortices discretised by vortex particles, regularised 2-D Biot–Savart over all pairs,
// midpoint rule.
//
// Same physics, state and integrator as the generated case: dx = 0.025, eps = 2 dx, dt = 0.01,
// u_i = Σ_j -ω_j (1 - exp(-d²/eps²))/(2π d²) perp(r_ij) (j ≠ i); r_half = r + u dt/2; u at
// r_half; r = r_old + u dt; then the case's diagnostics (left circulation, its centroid, the lag
// behind U t); steps shortened to land on the output times (every 0.1) as the runtime does.
// Structure of arrays, all N² pairs in a branch-free `omp simd` loop (the self term masked),
// the constant factors folded. exp stays a scalar libm call (as in ours: glibc's vector exp
// needs -ffast-math, which our builds do not use). Build: c++ -std=c++20 -O3 -march=native
// -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

constexpr double pi = 3.14159265358979323846, dx = 0.025, eps = 2 * dx, dt_case = 0.01,
                 out_every = 0.1;

void velocity(int n, const double* x, const double* y, const double* om, double* ux, double* uy) {
  const double ie2 = 1.0 / (eps * eps), c = 1.0 / (2 * pi);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i];
    double sx = 0, sy = 0;
#pragma omp simd reduction(+ : sx, sy)
    for (int j = 0; j < n; ++j) {
      const double rx = x[j] - xi, ry = y[j] - yi, d2 = rx * rx + ry * ry;
      const double f = d2 > 0 ? om[j] * c * (1 - std::exp(-d2 * ie2)) / d2 : 0.0;
      sx += f * ry;  // -ω f perp(r) = -ω f (-r_y, r_x)
      sy -= f * rx;
    }
    ux[i] = sx;
    uy[i] = sy;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args arg = hand::parse_args(argc, argv);
  const hand::Snapshot s = hand::read_vtk(arg.init);
  const int n = s.n;
  std::vector<double> x = s.column("r", 0), y = s.column("r", 1), om = s.column("omega", 0),
                      id = s.column("id", 0), gid = s.column("gid", 0), ux(n), uy(n), hx(n), hy(n);
  const double U = 1.0 / (2 * pi * 1.0);
  double t = 0, next_out = out_every, Gleft = 0, xc = 0, yc = 0, lag = 0;
  const double t0 = hand::now();
  for (int step = 0; step < arg.steps; ++step) {
    double dt = dt_case;
    const bool hit = t + dt >= next_out - 1e-9 * dt;
    if (hit) dt = next_out - t;
    velocity(n, x.data(), y.data(), om.data(), ux.data(), uy.data());
    for (int i = 0; i < n; ++i) {
      hx[i] = x[i], hy[i] = y[i];
      x[i] += ux[i] * (dt / 2), y[i] += uy[i] * (dt / 2);
    }
    velocity(n, x.data(), y.data(), om.data(), ux.data(), uy.data());
    double g = 0, gx = 0, gy = 0;
    for (int i = 0; i < n; ++i) {
      x[i] = hx[i] + ux[i] * dt, y[i] = hy[i] + uy[i] * dt;
      const double w = gid[i] == 0 ? om[i] : 0.0;
      g += w, gx += w * x[i], gy += w * y[i];
    }
    Gleft = g, xc = gx / g, yc = gy / g, lag = yc - U * (t + dt);
    t = hit ? next_out : t + dt;
    if (hit) next_out += out_every;
  }
  hand::report(hand::now() - t0, arg.steps, n);
  std::fprintf(stderr, "dvm: t %.9g Gleft %.9g xc %.9g yc %.9g lag %.9g\n", t, Gleft, xc, yc, lag);
  if (arg.out)
    hand::write_csv(arg.out, {"id", "r.x", "r.y", "u.x", "u.y"}, {&id, &x, &y, &ux, &uy});
  return 0;
}
