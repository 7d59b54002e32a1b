// bench/hand/md.cpp — hand-written baseline for examples/lj_fluid (lib/md.ntl): a Lennard-Jones
// liquid, 864 atoms in a periodic box, velocity Verlet.
//
// Same physics, state and integrator as the generated case: eps = sigma = m = 1, cut-off 2.5,
// dt = 0.005, the box [0, L)³ with L = 6 (4/0.8442)^(1/3) and cells of L/4; step: (first step
// only) v -= mean(v); r += v dt + a dt²/2 (wrapped); a = Σ -48/d² (s6² - s6/2) r_ij with
// s6 = (σ²/d²)³; v += (a + a_old) dt/2; φ_i = Σ 4 (s6² - s6) in the same loop; K, U, T
// reductions. An expert's version: atoms re-sorted by cell every step (counting sort, SoA),
// the periodic image chosen once per neighbour cell (a shift vector, no per-pair rounding), no
// sqrt (s6 from 1/d²), the cut-off as a mask. Full neighbour loop (each pair at both ends, as
// ours: Newton's third law would halve the pair work but needs atomics or per-thread
// buffers with OpenMP). Build: c++ -std=c++20 -O3 -march=native -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

constexpr double eps = 1.0, sigma = 1.0, rc = 2.5, dt = 0.005, dens = 0.8442, T0 = 1.44;
constexpr int ncell = 4, natoms = 864;

struct Atoms {
  std::vector<double> x, y, z, vx, vy, vz, ax, ay, az, id, phi;
  std::vector<double*> all() { return {x.data(), y.data(), z.data()}; }
};

struct PeriodicCells {
  double L = 0, inv = 0;
  std::vector<int> start, cell, perm, count;

  void sort(const Atoms& a) {
    const int n = int(a.x.size()), nc = ncell * ncell * ncell;
    cell.resize(n);
    for (int i = 0; i < n; ++i) {
      const int cx = std::min(int(a.x[i] * inv), ncell - 1),
                cy = std::min(int(a.y[i] * inv), ncell - 1),
                cz = std::min(int(a.z[i] * inv), ncell - 1);
      cell[i] = cx + ncell * (cy + ncell * cz);
    }
    count.assign(nc + 1, 0);
    for (int i = 0; i < n; ++i) ++count[cell[i] + 1];
    for (int c = 0; c < nc; ++c) count[c + 1] += count[c];
    start = count;
    perm.resize(n);
    for (int i = 0; i < n; ++i) perm[count[cell[i]]++] = i;
  }
};

void reorder(Atoms& a, const std::vector<int>& perm) {
  std::vector<double> scratch;
  for (auto* v : {&a.x, &a.y, &a.z, &a.vx, &a.vy, &a.vz, &a.ax, &a.ay, &a.az, &a.id, &a.phi})
    hand::permute(*v, perm, scratch);
}

/// a and φ of every atom from its 27 neighbour cells (periodic images by a shift per cell).
void forces(Atoms& a, const PeriodicCells& g) {
  const double rc2 = rc * rc, s2 = sigma * sigma, L = g.L;
  const double *x = a.x.data(), *y = a.y.data(), *z = a.z.data();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < ncell * ncell * ncell; ++c) {
    const int cx = c % ncell, cy = (c / ncell) % ncell, cz = c / (ncell * ncell);
    for (int i = g.start[c]; i < g.start[c + 1]; ++i) {
      double fx = 0, fy = 0, fz = 0, ph = 0;
      for (int oz = -1; oz <= 1; ++oz)
        for (int oy = -1; oy <= 1; ++oy)
          for (int ox = -1; ox <= 1; ++ox) {
            const int nx = cx + ox, ny = cy + oy, nz = cz + oz;
            const int wx = (nx + ncell) % ncell, wy = (ny + ncell) % ncell,
                      wz = (nz + ncell) % ncell;
            const double sx = nx < 0        ? -L
                              : nx >= ncell ? L
                                            : 0.0,
                         sy = ny < 0        ? -L
                              : ny >= ncell ? L
                                            : 0.0,
                         sz = nz < 0        ? -L
                              : nz >= ncell ? L
                                            : 0.0;
            const int cj = wx + ncell * (wy + ncell * wz);
            const double xi = x[i] - sx, yi = y[i] - sy, zi = z[i] - sz;
#pragma omp simd reduction(+ : fx, fy, fz, ph)
            for (int j = g.start[cj]; j < g.start[cj + 1]; ++j) {
              const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
              const double d2 = dx * dx + dy * dy + dz * dz;
              const bool in = d2 < rc2 && d2 > 0.0;
              const double ir2 = in ? 1.0 / d2 : 0.0;
              const double s6 = s2 * s2 * s2 * ir2 * ir2 * ir2;
              const double f = -48.0 * eps * ir2 * (s6 * s6 - 0.5 * s6);
              fx += f * dx;
              fy += f * dy;
              fz += f * dz;
              ph += 4.0 * eps * (s6 * s6 - s6);
            }
          }
      a.ax[i] = fx;
      a.ay[i] = fy;
      a.az[i] = fz;
      a.phi[i] = ph;
    }
  }
}

double wrap(double v, double L) {
  return v >= L ? v - L : v < 0.0 ? v + L : v;
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args arg = hand::parse_args(argc, argv);
  const hand::Snapshot s = hand::read_vtk(arg.init);
  const int n = s.n;
  if (n != natoms) std::fprintf(stderr, "md: %d atoms (the case has %d)\n", n, natoms);
  const std::vector<double> zero(n, 0.0);
  Atoms a{s.column("r", 0),
          s.column("r", 1),
          s.column("r", 2),
          s.column("v", 0),
          s.column("v", 1),
          s.column("v", 2),
          zero,
          zero,
          zero,
          s.column("id", 0),
          zero};  // a starts at 0 (the case)
  PeriodicCells g;
  g.L = 6 * std::cbrt(4 / dens);
  g.inv = ncell / g.L;
  std::vector<double> oax(n), oay(n), oaz(n);
  double K = 0, U = 0, Etot = 0, Temp = T0;
  const double t0 = hand::now();
  for (int step = 0; step < arg.steps; ++step) {
    if (step == 0) {  // zero_momentum, where t == 0
      double mx = 0, my = 0, mz = 0;
      for (int i = 0; i < n; ++i) mx += a.vx[i], my += a.vy[i], mz += a.vz[i];
      mx /= n, my /= n, mz /= n;
      for (int i = 0; i < n; ++i) a.vx[i] -= mx, a.vy[i] -= my, a.vz[i] -= mz;
    }
    for (int i = 0; i < n; ++i) {
      a.x[i] = wrap(a.x[i] + a.vx[i] * dt + a.ax[i] * (dt * dt / 2), g.L);
      a.y[i] = wrap(a.y[i] + a.vy[i] * dt + a.ay[i] * (dt * dt / 2), g.L);
      a.z[i] = wrap(a.z[i] + a.vz[i] * dt + a.az[i] * (dt * dt / 2), g.L);
    }
    g.sort(a);
    reorder(a, g.perm);
    oax = a.ax, oay = a.ay, oaz = a.az;
    forces(a, g);
    K = 0, U = 0;
    for (int i = 0; i < n; ++i) {
      a.vx[i] += (a.ax[i] + oax[i]) * (dt / 2);
      a.vy[i] += (a.ay[i] + oay[i]) * (dt / 2);
      a.vz[i] += (a.az[i] + oaz[i]) * (dt / 2);
      K += (a.vx[i] * a.vx[i] + a.vy[i] * a.vy[i] + a.vz[i] * a.vz[i]) / 2;
      U += a.phi[i];
    }
    U /= 2;
    Etot = K + U;
    Temp = 2 * K / (3 * (natoms - 1));
  }
  hand::report(hand::now() - t0, arg.steps, n);
  std::fprintf(stderr, "md: K %.9g U %.9g Etot %.9g T %.9g\n", K, U, Etot, Temp);
  if (arg.out)
    hand::write_csv(arg.out, {"id", "r.x", "r.y", "r.z", "v.x", "v.y", "v.z"},
                    {&a.id, &a.x, &a.y, &a.z, &a.vx, &a.vy, &a.vz});
  return 0;
}
