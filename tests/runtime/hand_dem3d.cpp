// A hand-written case in the generated shape, sized like the DEM benchmark of
// shared/design/benchmarks.md (a settling bed of spheres in a box of mirror walls), used to
// measure the runtime's costs (NRT_PROFILE=1). The C++ for:
//
//   dimensions 3
//   const R = 0.004, rho = 7850, m = rho * 4/3 * pi * R^3, s = 2.1 * R, g = [0, 0, -9.81]
//   param nx = 25, ny = 25, nz = 16
//   param kn = 2e3, cn = 0.05            // normal stiffness (Hertz, N/m^1.5) and damping
//   var dt = 5e-5, Ek = 0
//   domain { cell = 2*R  min = [0, 0, 0]  max = [nx*s, ny*s, max(nx, ny)*s]  boundary = symmetric }
//   particles bed = lattice(origin = [0, 0, 0], size = [nx*s, ny*s, nz*s], spacing = s)
//   field v : vector = [rand(-0.1, 0.1), rand(-0.1, 0.1), rand(-0.1, 0.1)]
//   field a : vector = 0
//   pair hertz(v, kn, cn) : vector within 2*R {
//     let delta = 2*R - d_ij
//     sum -(kn * delta * sqrt(delta) + cn * dot(v[j] - v[i], n_ij) * sqrt(delta)) * n_ij / m
//   }
//   step {
//     contact: a = hertz(v, kn, cn) + g
//     v = euler(v, a, dt)
//     r = euler(r, v, dt)
//     Ek = sum(0.5 * m * dot(v, v))
//   }
//   run for 2000 steps
//   output every 0.05
#include <nrt/case.hpp>

struct Case {
  static constexpr int dim = 3;
  using V = nrt::Vec<3>;
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double R = 0.004, rho = 7850, m = rho * 4.0 / 3.0 * pi * R * R * R;
  static constexpr double s = 2.1 * R;
  static constexpr V g = V{{0.0, 0.0, -9.81}};

  struct Fields : nrt::Particles<3> {
    std::vector<V> v, a;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
      f("a", a, nrt::FieldTraits{});
    }
  };
  struct Globals {
    double nx = 0, ny = 0, nz = 0, kn = 0, cn = 0, dt = 0, Ek = 0;
    template <class F>
    void visit(F&& f) {
      f("nx", nx, nrt::GlobalKind::param);
      f("ny", ny, nrt::GlobalKind::param);
      f("nz", nz, nrt::GlobalKind::param);
      f("kn", kn, nrt::GlobalKind::param);
      f("cn", cn, nrt::GlobalKind::param);
      f("dt", dt, nrt::GlobalKind::var);
      f("Ek", Ek, nrt::GlobalKind::var);
    }
  };

  static void init(nrt::State<Case>& st) {
    auto& G = st.g;
    G.nx = st.param("nx", 25);
    G.ny = st.param("ny", 25);
    G.nz = st.param("nz", 16);
    G.kn = st.param("kn", 2e3);
    G.cn = st.param("cn", 0.05);
    G.dt = 5e-5;
    G.Ek = 0;
  }

  static nrt::CaseInfo<3> info(const Globals& G) {
    nrt::CaseInfo<3> c;
    c.name = "hand_dem3d";
    c.source_dir = NAUT_SOURCE_DIR "/tests/runtime";
    c.domain.min = V{};
    c.domain.max = V{{G.nx * s, G.ny * s, nrt::max(G.nx, G.ny) * s}};
    c.domain.cell = V::splat(2 * R);
    for (auto& b : c.domain.boundary) b = nrt::Boundary::symmetric;
    c.end_steps = 2000;
    return c;
  }

  static void create(nrt::State<Case>& st) {
    auto& P = st.p;
    auto& G = st.g;
    st.add_lattice(V{}, V{{G.nx * s, G.ny * s, G.nz * s}}, V::splat(s), 0);
    for (int i = 0; i < st.n; ++i)
      P.v[i] = V{{st.rand(P.id[i], 1, -0.1, 0.1), st.rand(P.id[i], 2, -0.1, 0.1),
                  st.rand(P.id[i], 3, -0.1, 0.1)}};
  }

  static nrt::Status step(nrt::State<Case>& st) {
    auto& P = st.p;
    auto& G = st.g;
    int n = st.n;
    {  // contact: a = hertz(v, kn, cn) + g
      const auto& nb = st.neighbours();
      st.refresh(P.v);
      const double kn = G.kn, cn = G.cn;
      constexpr double within2 = 4 * R * R;
      int bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > nrt::parallel_min_pair)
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
            const double delta = 2 * R - d_ij, sd = std::sqrt(delta);
            acc += -(kn * delta * sd + cn * nrt::dot(P.v[j] - vi, n_ij) * sd) * n_ij / m;
          }
        }
        P.a[i] = acc + g;
        if (!nrt::is_finite(P.a[i]) && i < bad) bad = i;
      }
      if (!st.finite_at(P.a, bad, "equation 'contact' (dem3d.ntl:19)", "a"))
        return nrt::Status::failed;
    }
    // v = euler(v, a, dt)
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i) P.v[i] = nrt::euler(P.v[i], P.a[i], st.dt);
    if (!st.finite(P.v, "the equation at dem3d.ntl:20", "v")) return nrt::Status::failed;
      // r = euler(r, v, dt)
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i) P.r[i] = nrt::euler(P.r[i], P.v[i], st.dt);
    if (!st.finite(P.r, "the equation at dem3d.ntl:21", "r")) return nrt::Status::failed;
    st.moved();
    n = st.n;
    // Ek = sum(0.5 * m * dot(v, v))
    G.Ek = nrt::reduce_sum(n, [&](int i) { return 0.5 * m * nrt::dot(P.v[i], P.v[i]); });
    if (!st.finite_global(G.Ek, "the equation at dem3d.ntl:22", "Ek")) return nrt::Status::failed;
    return nrt::Status::ok;
  }

  static double output_interval(const nrt::State<Case>&) {
    return 0.05;
  }
};

int main(int argc, char** argv) {
  return nrt::run<Case>(argc, argv);
}
