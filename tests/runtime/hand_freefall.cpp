// A hand-written case in the generated shape: free fall in 3-D with periodic x/y and a cutoff
// floor (particles that fall through it are removed). The C++ for:
//
//   dimensions 3
//   const g = [0, 0, -9.81]
//   param vx = 0.3, vy = -0.7
//   var dt = 1/64
//   domain { cell = 0.25  min = [0, 0, -4]  max = [1, 1, 4]  boundary = [periodic, periodic,
//   cutoff] } particles top = lattice(origin = [0, 0, 2], size = [1, 1, 0.25], spacing = 0.25)
//   particles low = lattice(origin = [0, 0, -3.5], size = [1, 1, 0.5], spacing = [0.25, 0.25, 0.5])
//   field v : vector = [vx, vy, 0]
//   step {
//     v = euler(v, g, dt)
//     r = euler(r, v, dt)
//   }
//   run until t >= 1
//   output every 0.25
#include <nrt/case.hpp>

struct Case {
  static constexpr int dim = 3;
  using V = nrt::Vec<3>;
  static constexpr V g = V{{0.0, 0.0, -9.81}};

  struct Fields : nrt::Particles<3> {
    std::vector<V> v;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
    }
  };
  struct Globals {
    double vx = 0.0, vy = 0.0, dt = 0.0;
    template <class F>
    void visit(F&& f) {
      f("vx", vx, nrt::GlobalKind::param);
      f("vy", vy, nrt::GlobalKind::param);
      f("dt", dt, nrt::GlobalKind::var);
    }
  };

  static void init(nrt::State<Case>& s) {
    auto& G = s.g;
    G.vx = s.param("vx", 0.3);
    G.vy = s.param("vy", -0.7);
    G.dt = 1.0 / 64.0;
  }

  static nrt::CaseInfo<3> info(const Globals&) {
    nrt::CaseInfo<3> c;
    c.name = "hand_freefall";
    c.source_dir = NAUT_SOURCE_DIR "/tests/runtime";
    c.domain.min = V{{0.0, 0.0, -4.0}};
    c.domain.max = V{{1.0, 1.0, 4.0}};
    c.domain.cell = V::splat(0.25);
    c.domain.boundary[0] = nrt::Boundary::periodic;
    c.domain.boundary[1] = nrt::Boundary::periodic;
    c.domain.boundary[2] = nrt::Boundary::cutoff;
    c.end_time = 1.0;
    return c;
  }

  static void create(nrt::State<Case>& s) {
    auto& P = s.p;
    auto& G = s.g;
    s.add_lattice(V{{0.0, 0.0, 2.0}}, V{{1.0, 1.0, 0.25}}, V::splat(0.25), 0);
    s.add_lattice(V{{0.0, 0.0, -3.5}}, V{{1.0, 1.0, 0.5}}, V{{0.25, 0.25, 0.5}}, 1);
    for (int i = 0; i < s.n; ++i) P.v[i] = V{{G.vx, G.vy, 0.0}};
  }

  static nrt::Status step(nrt::State<Case>& s) {
    auto& P = s.p;
    const int n = s.n;
    // v = euler(v, g, dt)
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i) P.v[i] = nrt::euler(P.v[i], g, s.dt);
    if (!s.finite(P.v, "the equation at hand_freefall.ntl:11", "v")) return nrt::Status::failed;
      // r = euler(r, v, dt)
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min)
    for (int i = 0; i < n; ++i) P.r[i] = nrt::euler(P.r[i], P.v[i], s.dt);
    if (!s.finite(P.r, "the equation at hand_freefall.ntl:12", "r")) return nrt::Status::failed;
    s.moved();
    return nrt::Status::ok;
  }

  static double output_interval(const nrt::State<Case>&) {
    return 0.25;
  }
};

int main(int argc, char** argv) {
  return nrt::run<Case>(argc, argv);
}
