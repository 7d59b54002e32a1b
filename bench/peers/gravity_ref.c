// gravity_ref.c — the hand-written reference for bench/cases/gravity.ntl: direct-sum gravity.
//
// The same bodies (NX × NY × NZ unit masses on a unit lattice, G = 1, Plummer softening 0.1)
// and the same kick–drift–kick leapfrog with one force evaluation per step, all N² pairs,
// as a plain structure-of-arrays C loop that the compiler vectorises (`omp simd`), optionally
// on several threads.
//
// Build: cc -O3 -march=native -ffast-math -fopenmp gravity_ref.c -o gravity_ref -lm
//        (-ffast-math lets it use the reciprocal square root; energies agree to ~9 digits)
// Run:   ./gravity_ref NX NY NZ STEPS THREADS
// Prints "loop T s for S steps with N bodies" (the time of the stepping loop only).
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

static void forces(int n, const double* x, const double* y, const double* z, double* ax, double* ay,
                   double* az, double eps2) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double sx = 0.0, sy = 0.0, sz = 0.0;
    const double xi = x[i], yi = y[i], zi = z[i];
#pragma omp simd reduction(+ : sx, sy, sz)
    for (int j = 0; j < n; ++j) {
      const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
      const double d2 = dx * dx + dy * dy + dz * dz + eps2;
      const double w = (j == i) ? 0.0 : 1.0 / (d2 * __builtin_sqrt(d2));
      sx += dx * w;
      sy += dy * w;
      sz += dz * w;
    }
    ax[i] = sx;
    ay[i] = sy;
    az[i] = sz;
  }
}

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s NX NY NZ STEPS THREADS\n", argv[0]);
    return 1;
  }
  const int nx = atoi(argv[1]), ny = atoi(argv[2]), nz = atoi(argv[3]), steps = atoi(argv[4]);
  omp_set_num_threads(atoi(argv[5]));
  const int n = nx * ny * nz;
  double* b = calloc(9 * (size_t)n, sizeof(double));
  double *x = b, *y = b + n, *z = b + 2 * n, *vx = b + 3 * n, *vy = b + 4 * n, *vz = b + 5 * n;
  double *ax = b + 6 * n, *ay = b + 7 * n, *az = b + 8 * n;
  for (int k = 0, iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix, ++k) {
        x[k] = ix + 0.5;
        y[k] = iy + 0.5;
        z[k] = iz + 0.5;
      }
  const double dt = 1e-3, eps2 = 0.1 * 0.1;
  const double t0 = omp_get_wtime();
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i) {
      vx[i] += ax[i] * dt / 2;
      vy[i] += ay[i] * dt / 2;
      vz[i] += az[i] * dt / 2;
      x[i] += vx[i] * dt;
      y[i] += vy[i] * dt;
      z[i] += vz[i] * dt;
    }
    forces(n, x, y, z, ax, ay, az, eps2);
    for (int i = 0; i < n; ++i) {
      vx[i] += ax[i] * dt / 2;
      vy[i] += ay[i] * dt / 2;
      vz[i] += az[i] * dt / 2;
    }
  }
  const double t1 = omp_get_wtime();
  double e = 0.0;
  for (int i = 0; i < n; ++i) e += vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
  printf("loop %.6f s for %d steps with %d bodies (kinetic energy %.9g)\n", t1 - t0, steps, n,
         e / 2);
  free(b);
  return 0;
}
