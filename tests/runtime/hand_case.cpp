// A hand-written case in exactly the shape nautc generates (the reference for codegen; see
// runtime/API.md). It is the C++ for this .ntl:
//
//   dimensions 2
//   const R = 0.01, m = 1e-3, g = [0, -9.81]
//   param k = 50                       // contact stiffness
//   param nan_at = 1e30                // test hook: the probe equation writes NaN from t >= nan_at
//   var dt = 1e-4, E = 0, vmax = 0, n_moving = 0
//   domain { cell = 2*R  min = [0, 0]  max = [0.2, 0.2]  boundary = [periodic, symmetric] }
//   particles grains = lattice(origin = [0, 0.05], size = [0.2, 0.066], spacing = 2.2*R)
//   particles floor  = lattice(origin = [0, 0], size = [0.2, 0.02], spacing = 2*R) gid = 5
//   field v : vector = [rand(-0.05, 0.05), 0]
//   field a : vector = 0
//   field probe = 0
//   pair contact(v, k) : vector within 2*R {
//     let overlap = 2*R - d_ij
//     sum -k * overlap * n_ij / m - 0.1 * (v[i] - v[j]) / m * 1e-3
//   }
//   step {
//     contact: a = contact(v, k)
//     v = euler(v, a + g, dt) where gid == 0
//     r = euler(r, v, dt) where gid == 0
//     E = sum(0.5 * m * dot(v, v))
//     vmax = max(norm(v))
//     n_moving = sum(gid == 0 ? 1 : 0)
//     dt = min(1e-4, 0.02 * R / max(vmax, 1e-12))
//     probe: probe = t >= nan_at and id == 3 ? log(-1) : 0
//   }
//   run until t >= 0.05
//   output every 0.01
#include <nrt/case.hpp>

struct Case {
  static constexpr int dim = 2;
  using V = nrt::Vec<2>;
  using M = nrt::Mat<2>;

  // ---- constants (folded by the compiler) ----
  static constexpr double R = 0.01;
  static constexpr double m = 1e-3;
  static constexpr V g = V{{0.0, -9.81}};

  // ---- per-particle arrays: r, id, gid come from nrt::Particles ----
  struct Fields : nrt::Particles<2> {
    std::vector<V> v;
    std::vector<V> a;
    std::vector<double> probe;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
      f("a", a, nrt::FieldTraits{});
      f("probe", probe, nrt::FieldTraits{});
    }
  };

  // ---- params and vars (dt is always present) ----
  struct Globals {
    double k = 0.0;
    double nan_at = 0.0;
    double dt = 0.0;
    double E = 0.0;
    double vmax = 0.0;
    double n_moving = 0.0;
    template <class F>
    void visit(F&& f) {
      f("k", k, nrt::GlobalKind::param);
      f("nan_at", nan_at, nrt::GlobalKind::param);
      f("dt", dt, nrt::GlobalKind::var);
      f("E", E, nrt::GlobalKind::var);
      f("vmax", vmax, nrt::GlobalKind::var);
      f("n_moving", n_moving, nrt::GlobalKind::var);
    }
  };

  /// Params (through s.param, so --set applies) then vars, in declaration order.
  static void init(nrt::State<Case>& s) {
    auto& G = s.g;
    G.k = s.param("k", 50.0);
    G.nan_at = s.param("nan_at", 1e30);
    G.dt = 1e-4;
    G.E = 0.0;
    G.vmax = 0.0;
    G.n_moving = 0.0;
  }

  static nrt::CaseInfo<2> info(const Globals& G) {
    (void)G;
    nrt::CaseInfo<2> c;
    c.name = "hand_case";
    c.source_dir = NAUT_SOURCE_DIR "/tests/runtime";
    c.domain.min = V{{0.0, 0.0}};
    c.domain.max = V{{0.2, 0.2}};
    c.domain.cell = V::splat(2 * R);
    c.domain.boundary[0] = nrt::Boundary::periodic;
    c.domain.boundary[1] = nrt::Boundary::symmetric;
    c.end_time = 0.05;
    c.end_steps = -1;
    c.format = nrt::Format::vtk;
    c.seed = 0;
    return c;
  }

  /// Particle sets in order (ids follow), then every field's initial value in declaration order.
  static void create(nrt::State<Case>& s) {
    auto& P = s.p;
    s.add_lattice(V{{0.0, 0.05}}, V{{0.2, 0.066}}, V::splat(2.2 * R), 0);
    s.add_lattice(V{{0.0, 0.0}}, V{{0.2, 0.02}}, V::splat(2 * R), 5);
    const int n = s.n;
    for (int i = 0; i < n; ++i) P.v[i] = V{{s.rand(P.id[i], 1, -0.05, 0.05), 0.0}};
    for (int i = 0; i < n; ++i) P.a[i] = V{};
    for (int i = 0; i < n; ++i) P.probe[i] = 0.0;
  }

  /// The equations of one step, in order. Reads of dt mean s.dt (this step's, clipped); writes
  /// go to G.dt (the user's, used from the next step on).
  static nrt::Status step(nrt::State<Case>& s) {
    auto& P = s.p;
    auto& G = s.g;
    const int n = s.n;

    // contact: a = contact(v, k)      [a pair pass: v is read at j, so its ghosts are refreshed]
    {
      const auto& nb = s.neighbours();
      s.refresh(P.v);
      const double k = G.k;
      constexpr double within = 2 * R, within2 = within * within;
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min_pair)
      for (int i = 0; i < n; ++i) {
        const V ri = P.r[i], vi = P.v[i];
        V acc{};
        const int c = nb.cell_of(i);
        for (int o = 0; o < nb.stencil_size(); ++o) {
          const int cc = c + nb.stencil(o);
          for (int j = nb.cell_begin(cc), je = nb.cell_end(cc); j < je; ++j) {
            const V r_ij = P.r[j] - ri;
            const double d2 = nrt::dot(r_ij, r_ij);
            if (!(d2 > 0.0 && d2 < within2)) continue;
            const double d_ij = std::sqrt(d2);
            const V n_ij = r_ij / d_ij;
            const double overlap = 2 * R - d_ij;
            acc += -k * overlap * n_ij / m - 0.1 * (vi - P.v[j]) / m * 1e-3;
          }
        }
        P.a[i] = acc;
      }
      if (!s.finite(P.a, "equation 'contact' (hand_case.ntl:21)", "a")) return nrt::Status::failed;
    }

    // v = euler(v, a + g, dt) where gid == 0
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i)
      if (P.gid[i] == 0) P.v[i] = nrt::euler(P.v[i], P.a[i] + g, s.dt);
    if (!s.finite(P.v, "the equation at hand_case.ntl:22", "v")) return nrt::Status::failed;

      // r = euler(r, v, dt) where gid == 0      [writing r: check, then confine + mark the grid]
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i)
      if (P.gid[i] == 0) P.r[i] = nrt::euler(P.r[i], P.v[i], s.dt);
    if (!s.finite(P.r, "the equation at hand_case.ntl:23", "r")) return nrt::Status::failed;
    s.moved();
    const int n2 = s.n;  // moved() may remove particles (cutoff boundaries)

    // E = sum(0.5 * m * dot(v, v))
    G.E = nrt::reduce_sum(n2, [&](int i) { return 0.5 * m * nrt::dot(P.v[i], P.v[i]); });
    if (!s.finite_global(G.E, "the equation at hand_case.ntl:24", "E")) return nrt::Status::failed;

    // vmax = max(norm(v))
    G.vmax = nrt::reduce_max(n2, [&](int i) { return nrt::norm(P.v[i]); });
    if (!s.finite_global(G.vmax, "the equation at hand_case.ntl:25", "vmax"))
      return nrt::Status::failed;

    // n_moving = sum(gid == 0 ? 1 : 0)
    G.n_moving = nrt::reduce_sum(n2, [&](int i) { return P.gid[i] == 0 ? 1.0 : 0.0; });

    // dt = min(1e-4, 0.02 * R / max(vmax, 1e-12))
    G.dt = nrt::min(1e-4, 0.02 * R / nrt::max(G.vmax, 1e-12));
    if (!s.positive_dt("the equation at hand_case.ntl:27")) return nrt::Status::failed;

    // probe: probe = t >= nan_at and id == 3 ? log(-1) : 0
    {
      const double t = s.t, nan_at = G.nan_at;
#pragma omp parallel for schedule(static) if (n2 > nrt::parallel_min)
      for (int i = 0; i < n2; ++i)
        P.probe[i] = (t >= nan_at && P.id[i] == 3) ? nrt::log(-1.0) : 0.0;
      if (!s.finite(P.probe, "equation 'probe' (hand_case.ntl:28)", "probe"))
        return nrt::Status::failed;
    }
    return nrt::Status::ok;
  }

  /// `output every E`, evaluated after each output (dt here is the user's G.dt).
  static double output_interval(const nrt::State<Case>& s) {
    (void)s;
    return 0.01;
  }
};

int main(int argc, char** argv) {
  return nrt::run<Case>(argc, argv);
}
