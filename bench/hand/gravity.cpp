// bench/hand/gravity.cpp — hand-written baseline for bench/cases/gravity.ntl (lib/gravity.ntl
// nbody_soft): direct-sum softened gravity, all N² pairs, kick–drift–kick leapfrog.
//
// Same physics, state and integrator as the generated case: G = 1, eps = 0.1, dt = 1e-3,
// a_i = G Σ_j m_j r_ij / (d² + eps²)^(3/2); v += a dt/2, r += v dt, a = F/m, v += a dt/2.
// Structure of arrays; the j loop has no branch (the self term is exactly 0 because eps > 0)
// and vectorises (AVX2: 4 pairs per instruction; sqrt and division are IEEE: no -ffast-math,
// as our generated code). Build: c++ -std=c++20 -O3 -march=native -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

struct Bodies {
  std::vector<double> x, y, z, vx, vy, vz, ax, ay, az, m, id;
};

void forces(Bodies& b, double G, double eps2) {
  const int n = int(b.x.size());
  const double *x = b.x.data(), *y = b.y.data(), *z = b.z.data(), *m = b.m.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
    for (int j = 0; j < n; ++j) {
      const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
      const double d2 = dx * dx + dy * dy + dz * dz + eps2;
      const double w = m[j] / (d2 * std::sqrt(d2));
      sx += dx * w;
      sy += dy * w;
      sz += dz * w;
    }
    b.ax[i] = G * sx;
    b.ay[i] = G * sy;
    b.az[i] = G * sz;
  }
}

void kick(Bodies& b, double h) {
  const int n = int(b.x.size());
  for (int i = 0; i < n; ++i) {
    b.vx[i] += b.ax[i] * h;
    b.vy[i] += b.ay[i] * h;
    b.vz[i] += b.az[i] * h;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args a = hand::parse_args(argc, argv);
  const hand::Snapshot s = hand::read_vtk(a.init);
  Bodies b{s.column("r", 0), s.column("r", 1), s.column("r", 2), s.column("v", 0),
           s.column("v", 1), s.column("v", 2), s.column("a", 0), s.column("a", 1),
           s.column("a", 2), s.column("m", 0), s.column("id", 0)};
  const double G = 1.0, eps = 0.1, dt = 1e-3;
  const int n = s.n;
  const double t0 = hand::now();
  for (int step = 0; step < a.steps; ++step) {
    kick(b, dt / 2);
    for (int i = 0; i < n; ++i) {
      b.x[i] += b.vx[i] * dt;
      b.y[i] += b.vy[i] * dt;
      b.z[i] += b.vz[i] * dt;
    }
    forces(b, G, eps * eps);
    kick(b, dt / 2);
  }
  hand::report(hand::now() - t0, a.steps, n);
  if (a.out)
    hand::write_csv(a.out, {"id", "r.x", "r.y", "r.z", "v.x", "v.y", "v.z", "a.x", "a.y", "a.z"},
                    {&b.id, &b.x, &b.y, &b.z, &b.vx, &b.vy, &b.vz, &b.ax, &b.ay, &b.az});
  return 0;
}
