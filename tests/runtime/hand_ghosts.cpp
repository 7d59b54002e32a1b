// A hand-written case in the generated shape: neighbour sums over periodic images and symmetric
// mirrors, from a points file. The C++ for:
//
//   dimensions 2
//   domain { cell = 0.2  min = [0, 0]  max = [1, 1]  boundary = [periodic, symmetric] }
//   particles pts = file("ghosts.xyz") gid = 3
//   field v : vector = [2*id + 1, 2*id + 2]
//   field A : matrix = [[1 + id, 2], [3, 4]]
//   field w = id + 1 antisymmetric
//   field cnt = 0, ws = 0
//   field vs : vector = 0, rs : vector = 0
//   field As : matrix = 0
//   pair probe(v, A, w) within cell { sum [1, w[j], v[j], r_ij, A[j]] }   // (several sums)
//   step { cnt, ws, vs, rs, As = probe(v, A, w) }
//   run for 1 steps
//   output every 1
#include <nrt/case.hpp>

struct Case {
  static constexpr int dim = 2;
  using V = nrt::Vec<2>;
  using M = nrt::Mat<2>;

  struct Fields : nrt::Particles<2> {
    std::vector<V> v, vs, rs;
    std::vector<M> A, As;
    std::vector<double> w, cnt, ws;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
      f("A", A, nrt::FieldTraits{});
      f("w", w, nrt::FieldTraits{.antisymmetric = true});
      f("cnt", cnt, nrt::FieldTraits{});
      f("ws", ws, nrt::FieldTraits{});
      f("vs", vs, nrt::FieldTraits{});
      f("rs", rs, nrt::FieldTraits{});
      f("As", As, nrt::FieldTraits{});
    }
  };
  struct Globals {
    double dt = 0.0;
    template <class F>
    void visit(F&& f) {
      f("dt", dt, nrt::GlobalKind::var);
    }
  };

  static void init(nrt::State<Case>& s) { s.g.dt = 0.1; }

  static nrt::CaseInfo<2> info(const Globals&) {
    nrt::CaseInfo<2> c;
    c.name = "hand_ghosts";
    c.source_dir = NAUT_SOURCE_DIR "/tests/runtime";
    c.domain.min = V{{0.0, 0.0}};
    c.domain.max = V{{1.0, 1.0}};
    c.domain.cell = V::splat(0.2);
    c.domain.boundary[0] = nrt::Boundary::periodic;
    c.domain.boundary[1] = nrt::Boundary::symmetric;
    c.end_steps = 1;
    return c;
  }

  static void create(nrt::State<Case>& s) {
    auto& P = s.p;
    s.add_points("ghosts.xyz", 3);
    const int n = s.n;
    for (int i = 0; i < n; ++i) {
      const double id = static_cast<double>(P.id[i]);
      P.v[i] = V{{2 * id + 1, 2 * id + 2}};
      P.A[i] = M{{{1 + id, 2.0}, {3.0, 4.0}}};
      P.w[i] = id + 1;
    }
  }

  static nrt::Status step(nrt::State<Case>& s) {
    auto& P = s.p;
    const int n = s.n;
    const auto& nb = s.neighbours();
    s.refresh(P.v);
    s.refresh(P.A);
    s.refresh(P.w, true);
    constexpr double within2 = 0.2 * 0.2;
#pragma omp parallel for schedule(static) if (n > nrt::parallel_min_pair)
    for (int i = 0; i < n; ++i) {
      const V ri = P.r[i];
      double cnt = 0.0, ws = 0.0;
      V vs{}, rs{};
      M As{};
      const int c = nb.cell_of(i);
      for (int o = 0; o < nb.stencil_size(); ++o) {
        const int cc = c + nb.stencil(o);
        for (int j = nb.cell_begin(cc), je = nb.cell_end(cc); j < je; ++j) {
          const V r_ij = P.r[j] - ri;
          const double d2 = nrt::dot(r_ij, r_ij);
          if (!(d2 > 0.0 && d2 < within2)) continue;
          cnt += 1.0;
          ws += P.w[j];
          vs += P.v[j];
          rs += r_ij;
          As += P.A[j];
        }
      }
      P.cnt[i] = cnt;
      P.ws[i] = ws;
      P.vs[i] = vs;
      P.rs[i] = rs;
      P.As[i] = As;
    }
    return nrt::Status::ok;
  }

  static double output_interval(const nrt::State<Case>&) {
    return 1.0;
  }
};

int main(int argc, char** argv) {
  return nrt::run<Case>(argc, argv);
}
