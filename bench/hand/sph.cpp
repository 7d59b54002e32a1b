// bench/hand/sph.cpp — hand-written baseline for bench/cases/sph_dam_break.ntl (lib/sph.ntl): the
// 2-D weakly compressible dam break, Wendland C2, Tait EOS, Monaghan viscosity, XSPH, continuity
// density, predictor–corrector, adaptive dt.
//
// Same physics, state and integrator as the generated case: h = 1.3 dx, R = 2h (dx from the
// particle mass m = dx² ρ0), c0 = 10 √(2 g H), B = c0² ρ0/7, α = 0.1, ε = 0.5. Per stage:
//   ρ̇_i = -Σ m_j (v_j - v_i)·∇W;   p = B((ρ/ρ0)^7 - 1) (walls: max(ρ, ρ0));
//   a_i = g - Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇W + α c0 h Σ V_j min((v_j - v_i)·r_ij, 0)/d² ∇W;
//   u_i = v_i + ε Σ V_j (v_j - v_i) W            (a, u, v and r of the fluid only);
// ∇W = -W'(d) r_ij/d = 5c/h⁴ (1 - q/2)³ r_ij (no division by d), predictor to dt/2, corrector
// over dt from the start of the step, dt = ¼ min(h/(c0 + max|v|), √(h/max|a|)), steps shortened
// to land on the case's output times (every 0.02) as the runtime does.
// Particles re-sorted by cell (cells of R) after every position update, structure of arrays,
// the three x-neighbour cells of a row as one contiguous range, branch-free masked pair loops
// (`omp simd`), ONE pair pass per evaluation (as ours since the eos runs first). Full neighbour
// loops (each pair at both ends), as ours. Build: c++ -std=c++20
// -O3 -march=native -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

constexpr double pi = 3.14159265358979323846, rho0 = 1000, gamma_ = 7, alpha = 0.1, xeps = 0.5,
                 gy = -9.81;
constexpr double Hcol = 2, out_every = 0.02;
const double c0 = 10 * std::sqrt(2 * 9.81 * Hcol), Bt = c0 * c0 * rho0 / gamma_;

struct Fluid {
  std::vector<double> x, y, vx, vy, ax, ay, ux, uy, rho, rhod, p, m, gid, hvx, hvy, hrho, hx, hy,
      id;
  std::vector<double> vol, pr2;  // per evaluation: m/ρ and p/ρ² (no division in the pair loop)
  std::vector<std::vector<double>*> all() {
    return {&x, &y, &vx,  &vy,  &ax,  &ay,   &ux, &uy, &rho, &rhod,
            &p, &m, &gid, &hvx, &hvy, &hrho, &hx, &hy, &id};
  }
};

struct Kernel {  // Wendland C2 in 2-D with support R = 2h
  double h, ih, R2, cw, cg;
  explicit Kernel(double h_)
      : h(h_),
        ih(1 / h_),
        R2(4 * h_ * h_),
        cw(7.0 / (4 * pi) / (h_ * h_)),
        cg(5 * cw / (h_ * h_)) {}
};

void sort_cells(Fluid& f, hand::Grid<2>& g) {
  const int n = int(f.x.size());
  const double* xs[2] = {f.x.data(), f.y.data()};
  g.sort(n, xs);
  std::vector<double> scratch;
  for (auto* v : f.all()) hand::permute(*v, g.perm, scratch);
}

double eos(double rho, bool wall) {
  const double q = (wall ? std::max(rho, rho0) : rho) / rho0, q2 = q * q;
  return Bt * (q2 * q2 * q2 * q - 1);
}

/// ρ̇ of a wall particle i (walls take no a or u).
double wall_rate(const Fluid& f, const hand::Grid<2>& g, const Kernel& K, int i) {
  const double *x = f.x.data(), *y = f.y.data(), *vx = f.vx.data(), *vy = f.vy.data(),
               *m = f.m.data();
  const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i];
  double s = 0;
  for (int oy = -1; oy <= 1; ++oy) {
    const int row = g.cell[i] + oy * g.stride[1];
#pragma omp simd reduction(+ : s)
    for (int j = g.start[row - 1]; j < g.start[row + 2]; ++j) {
      const double rx = x[j] - xi, ry = y[j] - yi, d2 = rx * rx + ry * ry;
      const double u = 1 - 0.5 * K.ih * std::sqrt(d2);
      const double gw = (d2 < K.R2 && d2 > 0) ? K.cg * u * u * u : 0.0;  // ∇W = gw r_ij
      s += m[j] * gw * ((vx[j] - vxi) * rx + (vy[j] - vyi) * ry);
    }
  }
  return -s;
}

/// One evaluation of the rates: p from ρ first (it reads nothing else), then ONE pair pass
/// gives ρ̇, a and u of the fluid, ρ̇ only for the walls (nautc does the same: a plain loop for
/// the eos, then one pass whose momentum and xsph sums run only where gid == 0).
void rates(Fluid& f, const hand::Grid<2>& g, const Kernel& K) {
  const int n = int(f.x.size());
  f.vol.resize(n), f.pr2.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    f.p[i] = eos(f.rho[i], f.gid[i] != 0);
    f.vol[i] = f.m[i] / f.rho[i];
    f.pr2[i] = f.p[i] / (f.rho[i] * f.rho[i]);
  }
  const double *x = f.x.data(), *y = f.y.data(), *vx = f.vx.data(), *vy = f.vy.data(),
               *m = f.m.data(), *vol = f.vol.data(), *pr2 = f.pr2.data();
  const double visc = alpha * c0 * K.h;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (f.gid[i] != 0) {
      f.rhod[i] = wall_rate(f, g, K, i);
      continue;
    }
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], pi_r2 = pr2[i];
    double cs = 0, gx = 0, gy_ = 0, vsx = 0, vsy = 0, xs = 0, ys = 0;
    for (int oy = -1; oy <= 1; ++oy) {
      const int row = g.cell[i] + oy * g.stride[1];
#pragma omp simd reduction(+ : cs, gx, gy_, vsx, vsy, xs, ys)
      for (int j = g.start[row - 1]; j < g.start[row + 2]; ++j) {
        const double rx = x[j] - xi, ry = y[j] - yi, d2 = rx * rx + ry * ry;
        const bool in = d2 < K.R2 && d2 > 0;
        const double u = 1 - 0.5 * K.ih * std::sqrt(d2), u2 = u * u;
        const double gw = in ? K.cg * u2 * u : 0.0, w = in ? K.cw * u2 * u2 * (5 - 4 * u) : 0.0;
        const double dvx = vx[j] - vxi, dvy = vy[j] - vyi, Vj = vol[j], vr = dvx * rx + dvy * ry;
        const double pp = m[j] * (pi_r2 + pr2[j]) * gw;
        const double av = in ? Vj * std::min(vr, 0.0) / d2 * gw : 0.0;
        cs += m[j] * gw * vr;
        gx += pp * rx, gy_ += pp * ry;
        vsx += av * rx, vsy += av * ry;
        xs += Vj * w * dvx, ys += Vj * w * dvy;
      }
    }
    f.rhod[i] = -cs;
    f.ax[i] = -gx + visc * vsx;
    f.ay[i] = gy - gy_ + visc * vsy;
    f.ux[i] = vxi + xeps * xs;
    f.uy[i] = vyi + xeps * ys;
  }
}

void predict(Fluid& f, double h) {
  const int n = int(f.x.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    f.hrho[i] = f.rho[i];
    f.rho[i] += f.rhod[i] * h;
    if (f.gid[i] != 0) continue;
    f.hvx[i] = f.vx[i], f.hvy[i] = f.vy[i], f.hx[i] = f.x[i], f.hy[i] = f.y[i];
    f.vx[i] += f.ax[i] * h, f.vy[i] += f.ay[i] * h;
    f.x[i] += f.ux[i] * h, f.y[i] += f.uy[i] * h;
  }
}

void correct(Fluid& f, double dt) {
  const int n = int(f.x.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    f.rho[i] = f.hrho[i] + f.rhod[i] * dt;
    if (f.gid[i] != 0) continue;
    f.vx[i] = f.hvx[i] + f.ax[i] * dt, f.vy[i] = f.hvy[i] + f.ay[i] * dt;
    f.x[i] = f.hx[i] + f.ux[i] * dt, f.y[i] = f.hy[i] + f.uy[i] * dt;
  }
}

double next_dt(const Fluid& f, double h) {
  double vmax = 0, amax = 0;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    vmax = std::max(vmax, std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]));
    amax = std::max(amax, std::sqrt(f.ax[i] * f.ax[i] + f.ay[i] * f.ay[i]));
  }
  return 0.25 * std::min(h / (c0 + vmax), std::sqrt(h / amax));
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args arg = hand::parse_args(argc, argv);
  const hand::Snapshot s = hand::read_vtk(arg.init);
  const int n = s.n;
  Fluid f;
  const char* names[] = {"v", "v", "a", "a", "u", "u", "rho", "rho_dot", "p", "m", "gid"};
  const int comps[] = {0, 1, 0, 1, 0, 1, 0, 0, 0, 0, 0};
  f.x = s.column("r", 0), f.y = s.column("r", 1), f.id = s.column("id", 0);
  std::vector<double>* dst[] = {&f.vx,  &f.vy,   &f.ax, &f.ay, &f.ux, &f.uy,
                                &f.rho, &f.rhod, &f.p,  &f.m,  &f.gid};
  for (int k = 0; k < 11; ++k) *dst[k] = s.column(names[k], comps[k]);
  f.hvx = f.vx, f.hvy = f.vy, f.hrho = f.rho, f.hx = f.x, f.hy = f.y;
  const double dx = std::sqrt(f.m[0] / rho0), h = 1.3 * dx;
  const Kernel K(h);
  const double lo[2] = {*std::min_element(f.x.begin(), f.x.end()) - 0.2,
                        *std::min_element(f.y.begin(), f.y.end()) - 0.2};
  const double hi[2] = {*std::max_element(f.x.begin(), f.x.end()) + 0.2, 6.0};
  hand::Grid<2> g;
  g.init(lo, hi, 2 * h);
  double t = 0, dt = 1e-4, next_out = out_every;  // var dt = 1e-4 in the case
  const double t0 = hand::now();
  for (int step = 0; step < arg.steps; ++step) {
    double d = dt;
    const bool hit = t + dt >= next_out - 1e-9 * dt;
    if (hit) d = next_out - t;
    sort_cells(f, g);
    rates(f, g, K);
    predict(f, d / 2);
    sort_cells(f, g);
    rates(f, g, K);
    correct(f, d);
    dt = next_dt(f, h);
    t = hit ? next_out : t + d;
    if (hit) next_out += out_every;
  }
  hand::report(hand::now() - t0, arg.steps, n);
  std::fprintf(stderr, "sph: t = %.9g, next dt = %.9g\n", t, dt);
  if (arg.out)
    hand::write_csv(arg.out, {"id", "r.x", "r.y", "v.x", "v.y", "rho", "p", "a.x", "a.y"},
                    {&f.id, &f.x, &f.y, &f.vx, &f.vy, &f.rho, &f.p, &f.ax, &f.ay});
  return 0;
}
