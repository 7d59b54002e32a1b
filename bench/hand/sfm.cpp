// bench/hand/sfm.cpp — hand-written baseline for examples/evacuation (lib/sfm.ntl): 120 people
// leave a building (Helbing–Molnár social force, walls as fixed particles), explicit Euler.
//
// Same physics, state and integrator as the generated case: k = 1000, cell (= interaction
// range) 1 m, dt = 0.01; per person i: the 12 waypoint rules in order, then
//   a_i = Σ_j -(A_i exp((R_i + R_j - d)/B_i) + k max(R_i + R_j - d, 0) - (c_i + c_j)/2) n_ij/m_i
//         + (v0_i normalize(p0_i - r_i) - v_i)/tau_i            (0 < d < 1, people and walls j)
// v += a dt, r += v dt (people only), `inside` counted; steps shortened to land on the output
// times (every 0.1) as the runtime does. The box is periodic in the case, but every particle
// stays more than a cell from its edges, so no image is ever in range (checked each step).
// An expert's version: the pair sums only for the people (the walls' would be discarded),
// the particles re-sorted by cell every step (SoA), a row of three cells as one range.
// Build: c++ -std=c++20 -O3 -march=native -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

constexpr double L = 40, cs = 1, kb = 1000, dt_case = 0.01, out_every = 0.1;
constexpr double d_[12][2] = {{-13.5, 10}, {-6, 10}, {9, 14.5}, {13.5, 10}, {-6, 8}, {0, 8},
                              {6, 8},      {-9, 9},  {9, 9},    {-12, 0},   {12, 0}, {0, -10}};

struct Crowd {
  std::vector<double> x, y, vx, vy, ax, ay, px, py, A, B, c, m, v0, tau, R, gid, id;
  std::vector<std::vector<double>*> all() {
    return {&x, &y, &vx, &vy, &ax, &ay, &px, &py, &A, &B, &c, &m, &v0, &tau, &R, &gid, &id};
  }
};

/// The case's wp_1 … wp_12 (a later rule overrides an earlier one).
inline int waypoint(double x, double y, int k) {
  const bool rule[12] = {x < -9 && y > 10,
                         x > -9 && x < -3 && y > 10,
                         x > -3 && x < 9 && y > 10,
                         x > 9 && y > 10,
                         x > -9 && x < -3 && y<8, x> - 3 && x < 3 && y<8, x> 3 && x < 9 &&
                             y<8, x> - 9 && x < 0 && y > 8 && y<10, x> 0 && x < 9 && y > 8 &&
                             y < 10,
                         x < -9 && y<10, x> 9 && y < 10,
                         y < 0};
  for (int r = 0; r < 12; ++r)
    if (rule[r]) k = r;
  return k;
}

void accelerate(Crowd& p, const hand::Grid<2>& g, const std::vector<int>& people, double dt) {
  const double *x = p.x.data(), *y = p.y.data(), *R = p.R.data(), *c = p.c.data();
  const int np = int(people.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < np; ++k) {
    const int i = people[k];
    const double xi = x[i], yi = y[i], Ri = R[i], Ai = p.A[i], iBi = 1.0 / p.B[i], ci = c[i];
    int w = -1;
    for (int r = 0; r < 12; ++r)
      if (p.px[i] == d_[r][0] && p.py[i] == d_[r][1]) w = r;
    w = waypoint(xi, yi, w);
    if (w >= 0) p.px[i] = d_[w][0], p.py[i] = d_[w][1];
    double sx = 0, sy = 0;
    for (int oy = -1; oy <= 1; ++oy) {
      const int row = g.cell[i] + oy * g.stride[1];
      for (int j = g.start[row - 1]; j < g.start[row + 2]; ++j) {
        const double rx = x[j] - xi, ry = y[j] - yi, d2 = rx * rx + ry * ry;
        if (!(d2 < cs * cs && d2 > 0)) continue;
        const double d = std::sqrt(d2), ov = Ri + R[j] - d;
        const double f = -(Ai * std::exp(ov * iBi) + kb * std::max(ov, 0.0) - (ci + c[j]) / 2) / d;
        sx += f * rx, sy += f * ry;
      }
    }
    double ex = p.px[i] - xi, ey = p.py[i] - yi;
    const double el = std::sqrt(ex * ex + ey * ey);
    ex = el > 0 ? ex / el : 0.0, ey = el > 0 ? ey / el : 0.0;
    p.ax[i] = sx / p.m[i] + (p.v0[i] * ex - p.vx[i]) / p.tau[i];
    p.ay[i] = sy / p.m[i] + (p.v0[i] * ey - p.vy[i]) / p.tau[i];
    p.vx[i] += p.ax[i] * dt, p.vy[i] += p.ay[i] * dt;
  }
  for (int k = 0; k < np; ++k) {
    const int i = people[k];
    p.x[i] += p.vx[i] * dt, p.y[i] += p.vy[i] * dt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args arg = hand::parse_args(argc, argv);
  const hand::Snapshot s = hand::read_vtk(arg.init);
  const int n = s.n;
  Crowd p;
  p.x = s.column("r", 0), p.y = s.column("r", 1), p.vx = s.column("v", 0), p.vy = s.column("v", 1);
  p.ax = s.column("a", 0), p.ay = s.column("a", 1), p.px = s.column("p0", 0),
  p.py = s.column("p0", 1);
  p.A = s.column("A", 0), p.B = s.column("B", 0), p.c = s.column("c", 0), p.m = s.column("m", 0);
  p.v0 = s.column("v0", 0), p.tau = s.column("tau", 0), p.R = s.column("R", 0),
  p.gid = s.column("gid", 0);
  p.id = s.column("id", 0);
  const double lo[2] = {-L, -L}, hi[2] = {L, L};
  hand::Grid<2> g;
  g.init(lo, hi, cs);
  std::vector<int> people;
  std::vector<double> scratch;
  double t = 0, next_out = out_every, inside = 0;
  const double t0 = hand::now();
  for (int step = 0; step < arg.steps; ++step) {
    double dt = dt_case;
    const bool hit = t + dt >= next_out - 1e-9 * dt;
    if (hit) dt = next_out - t;
    const double* xs[2] = {p.x.data(), p.y.data()};
    g.sort(n, xs);
    for (auto* v : p.all()) hand::permute(*v, g.perm, scratch);
    people.clear();
    for (int i = 0; i < n; ++i)
      if (p.gid[i] == 1) people.push_back(i);
    accelerate(p, g, people, dt);
    inside = 0;
    for (int i : people) {
      inside += p.y[i] > 0 ? 1 : 0;
      if (std::abs(p.x[i]) > L - cs || std::abs(p.y[i]) > L - cs) {
        std::fprintf(stderr, "sfm: particle %.0f is within a cell of the periodic edge\n", p.id[i]);
        return 1;
      }
    }
    t = hit ? next_out : t + dt;
    if (hit) next_out += out_every;
  }
  hand::report(hand::now() - t0, arg.steps, n);
  std::fprintf(stderr, "sfm: t %.9g inside %.0f\n", t, inside);
  if (arg.out)
    hand::write_csv(arg.out, {"id", "r.x", "r.y", "v.x", "v.y", "a.x", "a.y", "p0.x", "p0.y"},
                    {&p.id, &p.x, &p.y, &p.vx, &p.vy, &p.ax, &p.ay, &p.px, &p.py});
  return 0;
}
