// A hand-written case in exactly the shape `nautc --mpi` generates (runtime/mpi/README.md, "The
// codegen diff"): tests/runtime/hand_case.cpp with the MPI state type, the collective
// reductions and nrt::mpi::run. It is the C++ for this .ntl:
//
//   dimensions 2
//   const R = 0.005, m = 1e-3, g = [0, -9.81]
//   param k = 50                       // contact stiffness
//   param nan_at = 1e30                // test hook: the probe equation writes NaN from t >= nan_at
//   param nan_id = 3                   //   for the particle with this id
//   var dt = 1e-4, E = 0, vmax = 0, n_moving = 0
//   domain { cell = 2*R  min = [0, 0]  max = [0.2, 0.2]  boundary = [periodic, symmetric] }
//   particles grains = lattice(origin = [0, 0.03], size = [0.2, 0.066], spacing = 2.2*R)
//   particles floor  = lattice(origin = [0, 0], size = [0.2, 0.02], spacing = 2*R) gid = 5
//   field v : vector = [rand(-1, 1), rand(-1, 1)]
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
//     probe: probe = t >= nan_at and id == nan_id ? log(-1) : 0
//   }
//   run until t >= 0.01
//   output every 0.002 as hdf5
#include <nrt/case.hpp>
#include <nrt/mpi/run.hpp>  // MPI: the MPI state and nrt::mpi::run

struct Case {
  static constexpr int dim = 2;
  using V = nrt::Vec<2>;
  using M = nrt::Mat<2>;
  using S = nrt::mpi::State<Case>;  // MPI: the state type of init/create/step/output_interval

  // ---- constants (folded by the compiler) ----
  static constexpr double R = 0.005;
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
    double nan_id = 0.0;
    double dt = 0.0;
    double E = 0.0;
    double vmax = 0.0;
    double n_moving = 0.0;
    template <class F>
    void visit(F&& f) {
      f("k", k, nrt::GlobalKind::param);
      f("nan_at", nan_at, nrt::GlobalKind::param);
      f("nan_id", nan_id, nrt::GlobalKind::param);
      f("dt", dt, nrt::GlobalKind::var);
      f("E", E, nrt::GlobalKind::var);
      f("vmax", vmax, nrt::GlobalKind::var);
      f("n_moving", n_moving, nrt::GlobalKind::var);
    }
  };

  static void init(S& s) {
    auto& G = s.g;
    G.k = s.param("k", 50.0);
    G.nan_at = s.param("nan_at", 1e30);
    G.nan_id = s.param("nan_id", 3.0);
    G.dt = 1e-4;
    G.E = 0.0;
    G.vmax = 0.0;
    G.n_moving = 0.0;
  }

  static nrt::CaseInfo<2> info(const Globals& G) {
    (void)G;
    nrt::CaseInfo<2> c;
    c.name = "mpi_hand_case";
    c.source_dir = ".";
    c.domain.min = V{{0.0, 0.0}};
    c.domain.max = V{{0.2, 0.2}};
    c.domain.cell = V::splat(2 * R);
    c.domain.boundary[0] = nrt::Boundary::periodic;
    c.domain.boundary[1] = nrt::Boundary::symmetric;
    c.end_time = 0.01;
    c.end_steps = -1;
    c.format = nrt::Format::hdf5;
    c.seed = 0;
    return c;
  }

  static void create(S& s) {  // MPI: add_lattice creates this rank's share (serial ids)
    auto& P = s.p;
    s.add_lattice(V{{0.0, 0.03}}, V{{0.2, 0.066}}, V::splat(2.2 * R), 0);
    s.add_lattice(V{{0.0, 0.0}}, V{{0.2, 0.02}}, V::splat(2 * R), 5);
    const int n = s.n;
    for (int i = 0; i < n; ++i)
      P.v[i] = V{{s.rand(P.id[i], 1, -1.0, 1.0), s.rand(P.id[i], 2, -1.0, 1.0)}};
    for (int i = 0; i < n; ++i) P.a[i] = V{};
    for (int i = 0; i < n; ++i) P.probe[i] = 0.0;
  }

  // The equations of one step, in the loop shape codegen emits (a `bad` mask per loop).
  static nrt::Status step(S& s) {
    auto& P = s.p;
    auto& G = s.g;

    // ---- loop 0 (neighbour pass): contact   [MPI: neighbours() builds the halo (the same
    // accessors as nrt::Neighbours), refresh exchanges v with the neighbour ranks]
    {
      const auto& nb = s.neighbours();
      s.refresh(P.v);
      const int n = s.n;
      const double k = G.k;
      constexpr double reach = 2 * R, reach2 = reach * reach;
      unsigned bad = 0;
#pragma omp parallel for schedule(dynamic, 32) reduction(| : bad) if (n > nrt::parallel_min_pair)
      for (int i = 0; i < n; ++i) {
        V s0 = V{};
        const int ci = nb.cell_of(i);
        for (int o = 0; o < nb.stencil_size(); ++o) {
          const int c = ci + nb.stencil(o);
          for (int j = nb.cell_begin(c), e = nb.cell_end(c); j < e; ++j) {
            const V r_ij = P.r[j] - P.r[i];
            const double d2 = nrt::dot(r_ij, r_ij);
            if (!(d2 < reach2)) continue;
            const double d_ij = std::sqrt(d2);
            const V n_ij = d_ij > 0.0 ? r_ij / d_ij : V{};
            if (d_ij > 0.0 && d_ij < reach) {
              const double overlap = 2 * R - d_ij;
              s0 += -k * overlap * n_ij / m - 0.1 * (P.v[i] - P.v[j]) / m * 1e-3;
            }
          }
        }
        const V v = s0;
        bad |= nrt::is_finite(v) ? 0u : 0x1u;
        P.a[i] = v;
      }
      bad = s.agree_bad(bad);  // MPI: every rank makes the same (collective) checks
      if (bad != 0u) {
        if ((bad & 0x1u) != 0u && !s.finite(P.a, "equation 'contact' (mpi_hand_case.ntl:21)", "a"))
          return nrt::Status::failed;
      }
    }

    // ---- loop 1 (particles): v, r
    {
      const int n = s.n;
      unsigned bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n > nrt::parallel_min)
      for (int i = 0; i < n; ++i) {
        if (P.gid[i] == 0) {  // v = euler(v, a + g, dt) where gid == 0
          const V v = nrt::euler(P.v[i], P.a[i] + g, s.dt);
          bad |= nrt::is_finite(v) ? 0u : 0x1u;
          P.v[i] = v;
        }
        if (P.gid[i] == 0) {  // r = euler(r, v, dt) where gid == 0
          const V v = nrt::euler(P.r[i], P.v[i], s.dt);
          bad |= nrt::is_finite(v) ? 0u : 0x2u;
          P.r[i] = v;
        }
      }
      bad = s.agree_bad(bad);  // MPI
      if (bad != 0u) {
        if ((bad & 0x1u) != 0u && !s.finite(P.v, "the equation at mpi_hand_case.ntl:22", "v"))
          return nrt::Status::failed;
        if ((bad & 0x2u) != 0u && !s.finite(P.r, "the equation at mpi_hand_case.ntl:23", "r"))
          return nrt::Status::failed;
      }
    }
    s.moved();  // MPI: confines, then migrates particles to their owners (s.n changes)

    // E = sum(0.5 * m * dot(v, v))       [MPI: s.reduce_* instead of nrt::reduce_*]
    const double red0 =
        s.reduce_sum(s.n, [&](int i) { return 0.5 * m * nrt::dot(P.v[i], P.v[i]); });
    if (!s.finite_global(red0, "the equation at mpi_hand_case.ntl:24", "E"))
      return nrt::Status::failed;
    G.E = red0;

    // vmax = max(norm(v))
    const double red1 = s.reduce_max(s.n, [&](int i) { return nrt::norm(P.v[i]); });
    if (!s.finite_global(red1, "the equation at mpi_hand_case.ntl:25", "vmax"))
      return nrt::Status::failed;
    G.vmax = red1;

    // n_moving = sum(gid == 0 ? 1 : 0)
    G.n_moving = s.reduce_sum(s.n, [&](int i) { return P.gid[i] == 0 ? 1.0 : 0.0; });

    // dt = min(1e-4, 0.02 * R / max(vmax, 1e-12))
    G.dt = nrt::min(1e-4, 0.02 * R / nrt::max(G.vmax, 1e-12));
    if (!s.positive_dt("the equation at mpi_hand_case.ntl:27")) return nrt::Status::failed;

    // ---- loop 2 (particles): probe = t >= nan_at and id == nan_id ? log(-1) : 0
    {
      const int n = s.n;
      const double t = s.t, nan_at = G.nan_at, nan_id = G.nan_id;
      unsigned bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n > nrt::parallel_min)
      for (int i = 0; i < n; ++i) {
        const double v =
            (t >= nan_at && static_cast<double>(P.id[i]) == nan_id) ? nrt::log(-1.0) : 0.0;
        bad |= nrt::is_finite(v) ? 0u : 0x1u;
        P.probe[i] = v;
      }
      bad = s.agree_bad(bad);  // MPI
      if (bad != 0u) {
        if ((bad & 0x1u) != 0u &&
            !s.finite(P.probe, "equation 'probe' (mpi_hand_case.ntl:28)", "probe"))
          return nrt::Status::failed;
      }
    }
    return nrt::Status::ok;
  }

  static double output_interval(const S& s) {
    (void)s;
    return 0.002;
  }
};

int main(int argc, char** argv) {
  return nrt::mpi::run<Case>(argc, argv);  // MPI: instead of nrt::run
}
