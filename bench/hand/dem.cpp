// bench/hand/dem.cpp — hand-written baseline for bench/cases/dem_bed.ntl (lib/dem.ntl): a settling
// bed of steel spheres, Hertz + Tsuji damping + Coulomb sliding friction with torques, six
// frictional walls, gravity, explicit Euler (v, then ω, then r with the new v).
//
// Same constants as the case (R = 4 mm, 7850 kg/m³, E = 2.06 MPa, ν = 0.33, e = 0.5 through
// dem.tsuji_alpha, μ = 0.3, dt = 5e-5 s); the box [0, NX s] × [0, NY s] × [0, max(NX, NY) s]
// with s = 2.1 R is recovered from the lattice of the initial state (NX s = max x + s/2).
// The formulas are lib/dem.ntl's `contact`, `contact_torque`, `wall` and `wall_torque`, with
// every pair constant (k, c, μ, the wall's k and c) folded once, δ^(1/4) and δ^(3/2) from one
// sqrt(sqrt) and a product, and the walls evaluated only for particles that touch them.
// Cell list: cells of s (≥ 2R), the particles re-sorted by cell every step (counting sort over
// the structure of arrays), the three x-neighbour cells of a row read as one contiguous range.
// Full neighbour loop (each contact at both ends, as ours). Build: c++ -std=c++20 -O3
// -march=native -fopenmp -fno-math-errno.
#include "hand.hpp"

namespace {

constexpr double R = 0.004, E = 2.06e6, nu = 0.33, e_rest = 0.5, mu = 0.3, dt = 5e-5, gz = -9.81;
constexpr double pi = 3.14159265358979323846;
const double mass = 7850 * 4.0 / 3.0 * pi * R * R * R, inertia = 0.4 * mass * R * R, s = 2.1 * R;
const double alpha =
    -std::log(e_rest) *
    (((((2.3136 * e_rest - 7.0864) * e_rest + 8.4911) * e_rest - 5.1237) * e_rest + 1.6738) *
         e_rest +
     0.44726);
// pair: k = 4/3 √(R R/(R + R)) E E/(E(1-ν²) + E(1-ν²)), c = α √(k m m/(m + m))
const double kp = 4.0 / 3.0 * std::sqrt(R * R / (R + R)) * E * E / (2 * E * (1 - nu * nu));
const double cp = alpha * std::sqrt(kp * mass * mass / (mass + mass));
// wall: k = 2/3 √R E/(1-ν²), c = α √(k m)
const double kw = 2.0 / 3.0 * std::sqrt(R) * E / (1 - nu * nu), cw = alpha * std::sqrt(kw * mass);

struct Spheres {
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, mx, my, mz, id;
};

void reorder(Spheres& p, const std::vector<int>& perm) {
  std::vector<double> scratch;
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.id})
    hand::permute(*v, perm, scratch);
}

struct Acc {
  double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;
};

/// Contact of i with j (0 < d < 2R), lib/dem.ntl `contact` + `contact_torque`.
inline void contact(const Spheres& p, int i, int j, double rx, double ry, double rz, double d2,
                    Acc& a) {
  const double d = std::sqrt(d2), inv = 1.0 / d;
  const double nx = rx * inv, ny = ry * inv, nz = rz * inv;
  const double delta = 2 * R - d, q = std::sqrt(std::sqrt(delta));  // δ^(1/4)
  const double dvx = p.vx[j] - p.vx[i], dvy = p.vy[j] - p.vy[i], dvz = p.vz[j] - p.vz[i];
  const double Fn =
      cp * (dvx * nx + dvy * ny + dvz * nz) * q - kp * (delta * q * q);  // δ^(3/2) = δ √δ
  const double arm = R - delta / 2;
  const double ox = arm * (p.wx[i] + p.wx[j]), oy = arm * (p.wy[i] + p.wy[j]),
               oz = arm * (p.wz[i] + p.wz[j]);
  const double vcx = dvx - (oy * nz - oz * ny), vcy = dvy - (oz * nx - ox * nz),
               vcz = dvz - (ox * ny - oy * nx);
  const double vn = vcx * nx + vcy * ny + vcz * nz;
  const double tx = vcx - vn * nx, ty = vcy - vn * ny, tz = vcz - vn * nz;
  const double tl = std::sqrt(tx * tx + ty * ty + tz * tz);
  const double ft = tl > 0 ? mu * std::max(-Fn, 0.0) / tl : 0.0;  // μ max(-Fn, 0) / |v_t|
  a.fx += Fn * nx + ft * tx;
  a.fy += Fn * ny + ft * ty;
  a.fz += Fn * nz + ft * tz;
  a.mx += ft * arm * (ny * tz - nz * ty);
  a.my += ft * arm * (nz * tx - nx * tz);
  a.mz += ft * arm * (nx * ty - ny * tx);
}

/// The plane with unit normal ±e_axis at distance `gap` from the centre (lib/dem.ntl `wall`).
inline void wall(const Spheres& p, int i, int axis, double sign, double gap, Acc& a) {
  const double ov = R - gap;
  if (!(ov > 0)) return;  // the case's terms are exactly 0 out of contact
  const double v[3] = {p.vx[i], p.vy[i], p.vz[i]}, w[3] = {p.wx[i], p.wy[i], p.wz[i]};
  double nw[3] = {0, 0, 0};
  nw[axis] = sign;
  const double q = std::sqrt(std::sqrt(ov));
  const double fn = kw * (ov * q * q) - cw * (sign * v[axis]) * q;
  const double arm = std::min(gap, R);
  // slip = v - arm ω × nw, without its normal part
  const double cr[3] = {w[1] * nw[2] - w[2] * nw[1], w[2] * nw[0] - w[0] * nw[2],
                        w[0] * nw[1] - w[1] * nw[0]};
  double sl[3] = {v[0] - arm * cr[0], v[1] - arm * cr[1], v[2] - arm * cr[2]};
  sl[axis] = 0.0;
  const double l = std::sqrt(sl[0] * sl[0] + sl[1] * sl[1] + sl[2] * sl[2]);
  const double ft = l > 0 ? mu * std::max(fn, 0.0) / l : 0.0;
  a.fx += fn * nw[0] - ft * sl[0];
  a.fy += fn * nw[1] - ft * sl[1];
  a.fz += fn * nw[2] - ft * sl[2];
  a.mx += arm * ft * (nw[1] * sl[2] - nw[2] * sl[1]);
  a.my += arm * ft * (nw[2] * sl[0] - nw[0] * sl[2]);
  a.mz += arm * ft * (nw[0] * sl[1] - nw[1] * sl[0]);
}

void forces(Spheres& p, const hand::Grid<3>& g, const double* box) {
  const int n = int(p.x.size());
  const double reach2 = (2 * R) * (2 * R);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    Acc a;
    const int c = g.cell[i];
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
    for (int oz = -1; oz <= 1; ++oz)
      for (int oy = -1; oy <= 1; ++oy) {
        const int row = c + oy * g.stride[1] + oz * g.stride[2];
        for (int j = g.start[row - 1], e = g.start[row + 2]; j < e; ++j) {
          const double rx = p.x[j] - xi, ry = p.y[j] - yi, rz = p.z[j] - zi;
          const double d2 = rx * rx + ry * ry + rz * rz;
          if (d2 < reach2 && d2 > 0) contact(p, i, j, rx, ry, rz, d2, a);
        }
      }
    wall(p, i, 0, 1.0, xi, a);
    wall(p, i, 0, -1.0, box[0] - xi, a);
    wall(p, i, 1, 1.0, yi, a);
    wall(p, i, 1, -1.0, box[1] - yi, a);
    wall(p, i, 2, 1.0, zi, a);
    wall(p, i, 2, -1.0, box[2] - zi, a);
    p.fx[i] = a.fx, p.fy[i] = a.fy, p.fz[i] = a.fz;
    p.mx[i] = a.mx, p.my[i] = a.my, p.mz[i] = a.mz;
  }
}

void integrate(Spheres& p) {
  const int n = int(p.x.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    p.vx[i] += (p.fx[i] / mass) * dt;
    p.vy[i] += (p.fy[i] / mass) * dt;
    p.vz[i] += (p.fz[i] / mass + gz) * dt;
    p.wx[i] += (p.mx[i] / inertia) * dt;
    p.wy[i] += (p.my[i] / inertia) * dt;
    p.wz[i] += (p.mz[i] / inertia) * dt;
    p.x[i] += p.vx[i] * dt;
    p.y[i] += p.vy[i] * dt;
    p.z[i] += p.vz[i] * dt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const hand::Args arg = hand::parse_args(argc, argv);
  const hand::Snapshot st = hand::read_vtk(arg.init);
  const int n = st.n;
  const std::vector<double> zero(n, 0.0);
  Spheres p{st.column("r", 0),
            st.column("r", 1),
            st.column("r", 2),
            st.column("v", 0),
            st.column("v", 1),
            st.column("v", 2),
            st.column("om", 0),
            st.column("om", 1),
            st.column("om", 2),
            zero,
            zero,
            zero,
            zero,
            zero,
            zero,
            st.column("id", 0)};
  const double mx = *std::max_element(p.x.begin(), p.x.end()),
               my = *std::max_element(p.y.begin(), p.y.end());
  const double nx = std::round(mx / s + 0.5), ny = std::round(my / s + 0.5);
  const double box[3] = {nx * s, ny * s, std::max(nx, ny) * s};
  const double lo[3] = {-2 * s, -2 * s, -2 * s},
               hi[3] = {box[0] + 2 * s, box[1] + 2 * s, box[2] + 2 * s};
  hand::Grid<3> g;
  g.init(lo, hi, s);
  const double t0 = hand::now();
  for (int step = 0; step < arg.steps; ++step) {
    const double* xs[3] = {p.x.data(), p.y.data(), p.z.data()};
    g.sort(n, xs);
    reorder(p, g.perm);
    forces(p, g, box);
    integrate(p);
  }
  hand::report(hand::now() - t0, arg.steps, n);
  if (arg.out)
    hand::write_csv(arg.out,
                    {"id", "r.x", "r.y", "r.z", "v.x", "v.y", "v.z", "om.x", "om.y", "om.z"},
                    {&p.id, &p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz});
  return 0;
}
