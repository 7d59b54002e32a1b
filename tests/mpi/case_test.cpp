// A hand-written case in the shape nautc generates (tests/runtime/hand_case.cpp), with the calls a
// `nautc --mpi` build makes (runtime/mpi/README.md): a 2-D DEM-like contact pair sum between
// grains and a floor, periodic in x and symmetric in y, plus an all-pairs gravity-like term (ring
// pass), reductions and an adaptive dt. The equations are written once, over the state type, so
// the same code runs serially (nrt::State) and under MPI (nrt::mpi::State):
//
//   dimensions 2
//   const R = 0.005, m = 1e-3, g = [0, -9.81], Gc = 1e-4, eps = 0.01
//   param k = 50
//   var dt = 1e-4, E = 0, vmax = 0
//   domain { cell = 2*R  min = [0, 0]  max = [0.2, 0.2]  boundary = [periodic, symmetric] }
//   particles grains = lattice(origin = [0, 0.03], size = [0.2, 0.08], spacing = 2.2*R)
//   particles floor  = lattice(origin = [0, 0], size = [0.2, 0.01], spacing = 2*R) gid = 5
//   field v : vector = [rand(-1, 1), rand(-1, 1)]
//   field a : vector = 0
//   field probe = 0
//   pair contact(v, k) : vector within 2*R { ... as in hand_case ... }
//   all attract : vector { sum Gc * m * r_ij / (d_ij^2 + eps^2)^1.5 }
//   step {
//     a = contact(v, k) + attract
//     v = euler(v, a + g, dt) where gid == 0
//     r = euler(r, v, dt) where gid == 0
//     E = sum(0.5 * m * dot(v, v));  vmax = max(norm(v))
//     dt = min(1e-4, 0.02 * R / max(vmax, 1e-12))
//     probe = step >= nan_step and id == 3 ? log(-1) : 0
//   }
#include <gtest/gtest.h>

#include <map>

#include <nrt/case.hpp>

#include "nrt/mpi/io.hpp"
#include "nrt/mpi/state.hpp"

namespace {

using nrt::mpi::Comm;

struct Case {
  static constexpr int dim = 2;
  using V = nrt::Vec<2>;
  static constexpr double R = 0.005, m = 1e-3, Gc = 1e-4, eps = 0.01;
  static constexpr V g = V{{0.0, -9.81}};

  struct Fields : nrt::Particles<2> {
    std::vector<V> v, a;
    std::vector<double> probe;
    template <class F>
    void visit(F&& f) {
      f("v", v, nrt::FieldTraits{});
      f("a", a, nrt::FieldTraits{});
      f("probe", probe, nrt::FieldTraits{});
    }
  };
  struct Globals {
    double k = 0, dt = 0, E = 0, vmax = 0;
    template <class F>
    void visit(F&& f) {
      f("k", k, nrt::GlobalKind::param);
      f("dt", dt, nrt::GlobalKind::var);
      f("E", E, nrt::GlobalKind::var);
      f("vmax", vmax, nrt::GlobalKind::var);
    }
  };

  template <class S>
  static void init(S& s) {
    s.g.k = s.param("k", 50.0);
    s.g.dt = 1e-4;
  }
  static nrt::CaseInfo<2> info(const Globals&) {
    nrt::CaseInfo<2> c;
    c.name = "mpi_case";
    c.domain.max = V{{0.2, 0.2}};
    c.domain.cell = V::splat(2 * R);
    c.domain.boundary[0] = nrt::Boundary::periodic;
    c.domain.boundary[1] = nrt::Boundary::symmetric;
    c.format = nrt::Format::none;
    return c;
  }
  template <class S>
  static void create(S& s) {
    auto& P = s.p;
    s.add_lattice(V{{0.0, 0.03}}, V{{0.2, 0.08}}, V::splat(2.2 * R), 0);
    s.add_lattice(V{{0.0, 0.0}}, V{{0.2, 0.01}}, V::splat(2 * R), 5);
    for (int i = 0; i < s.n; ++i)
      P.v[i] = V{{s.rand(P.id[i], 1, -1.0, 1.0), s.rand(P.id[i], 2, -1.0, 1.0)}};
    for (int i = 0; i < s.n; ++i) P.a[i] = V{}, P.probe[i] = 0.0;
  }

  // The calls that differ between the serial and the MPI build (what codegen switches).
  template <class F>
  static double sum(nrt::State<Case>&, int n, F&& f) {
    return nrt::reduce_sum(n, f);
  }
  template <class F>
  static double sum(nrt::mpi::State<Case>& s, int n, F&& f) {
    return s.reduce_sum(n, f);
  }
  template <class F>
  static double max(nrt::State<Case>&, int n, F&& f) {
    return nrt::reduce_max(n, f);
  }
  template <class F>
  static double max(nrt::mpi::State<Case>& s, int n, F&& f) {
    return s.reduce_max(n, f);
  }
  /// `all attract`: every particle's contribution (serial: one block, the whole state).
  template <class Out>
  static void attract(nrt::State<Case>& s, Out&& out) {
    std::vector<double> mass(static_cast<std::size_t>(s.n), m);
    out(nrt::mpi::Block<2>{0, s.n, s.p.r.data(), mass.data()});
  }
  template <class Out>
  static void attract(nrt::mpi::State<Case>& s, Out&& out) {
    std::vector<double> mass(static_cast<std::size_t>(s.n), m);
    nrt::mpi::ring_pass<2>(s.comm(), s.p.r.data(), mass.data(), s.n, out);
  }

  template <class S>
  static nrt::Status step(S& s, std::int64_t nan_step) {
    auto& P = s.p;
    auto& G = s.g;
    const int n = s.n;
    {
      const auto& nb = s.neighbours();  // MPI: sort + halo (when r changed)
      s.refresh(P.v);                   // MPI: halo exchange of every field read at j
      std::vector<nrt::mpi::Compensated<V>> far(static_cast<std::size_t>(n));
      attract(s, [&](const nrt::mpi::Block<2>& b) {  // all-pairs: no images, j over every block
        for (int i = 0; i < n; ++i)
          for (std::int64_t j = 0; j < b.count; ++j) {
            const V r_ij = b.r[j] - P.r[i];
            const double d2 = nrt::dot(r_ij, r_ij);
            if (d2 > 0.0) far[i].add(Gc * b.m[j] * r_ij / nrt::ipow(std::sqrt(d2 + eps * eps), 3));
          }
      });
      const double k = G.k;
      constexpr double within2 = 4 * R * R;
      for (int i = 0; i < n; ++i) {
        const V ri = P.r[i], vi = P.v[i];
        V acc{};
        nb.for_each_candidate(i, [&](int j) {
          const V r_ij = P.r[j] - ri;
          const double d2 = nrt::dot(r_ij, r_ij);
          if (!(d2 > 0.0 && d2 < within2)) return;
          const double d_ij = std::sqrt(d2);
          acc += -k * (2 * R - d_ij) * (r_ij / d_ij) / m - 0.1 * (vi - P.v[j]) / m * 1e-3;
        });
        P.a[i] = acc + far[i].value();
      }
      if (!s.finite(P.a, "equation 'a' (case:20)", "a")) return nrt::Status::failed;
    }
    for (int i = 0; i < n; ++i)
      if (P.gid[i] == 0) P.v[i] = nrt::euler(P.v[i], P.a[i] + g, s.dt);
    for (int i = 0; i < n; ++i)
      if (P.gid[i] == 0) P.r[i] = nrt::euler(P.r[i], P.v[i], s.dt);
    if (!s.finite(P.r, "equation 'r' (case:22)", "r")) return nrt::Status::failed;
    s.moved();
    const int n2 = s.n;
    G.E = sum(s, n2, [&](int i) { return 0.5 * m * nrt::dot(P.v[i], P.v[i]); });
    G.vmax = max(s, n2, [&](int i) { return nrt::norm(P.v[i]); });
    G.dt = nrt::min(1e-4, 0.02 * R / nrt::max(G.vmax, 1e-12));
    for (int i = 0; i < n2; ++i)
      P.probe[i] = (s.step >= nan_step && P.id[i] == 3) ? nrt::log(-1.0) : 0.0;
    if (!s.finite(P.probe, "equation 'probe' (case:26)", "probe")) return nrt::Status::failed;
    return nrt::Status::ok;
  }
};

struct Result {
  std::map<std::int64_t, std::array<double, 4>> by_id;  // r, v
  double E = 0, t = 0;
  std::int64_t steps = 0;
  nrt::Status status = nrt::Status::ok;
};

void distribute(nrt::State<Case>&) {}
void distribute(nrt::mpi::State<Case>& s) {  // MPI: after create / restart, before step 0
  s.distribute();
}

/// The time loop of nrt::run, reduced to what the comparison needs (fixed steps, no output).
template <class S>
Result run(S& s, int steps, std::int64_t nan_step = 1 << 30) {
  Case::init(s);
  s.setup(Case::info(s.g));
  Case::create(s);
  distribute(s);
  Result res;
  for (int k = 0; k < steps && res.status == nrt::Status::ok; ++k) {
    s.dt = s.g.dt;
    res.status = Case::step(s, nan_step);
    if (res.status != nrt::Status::ok) break;
    s.t += s.dt;
    ++s.step;
  }
  for (int i = 0; i < s.n; ++i)
    res.by_id[s.p.id[i]] = {s.p.r[i][0], s.p.r[i][1], s.p.v[i][0], s.p.v[i][1]};
  res.E = s.g.E;
  res.t = s.t;
  res.steps = s.step;
  return res;
}

/// Every rank's particles gathered by id on every rank (small test case only).
Result gather(const Comm& c, const Result& mine) {
  std::vector<double> flat;
  for (const auto& [id, x] : mine.by_id) {
    flat.push_back(static_cast<double>(id));
    flat.insert(flat.end(), x.begin(), x.end());
  }
  int count = static_cast<int>(flat.size());
  std::vector<int> counts(static_cast<std::size_t>(c.size)), offs(counts.size(), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, c.comm);
  for (int p = 1; p < c.size; ++p) offs[p] = offs[p - 1] + counts[p - 1];
  std::vector<double> all(static_cast<std::size_t>(offs.back() + counts.back()));
  MPI_Allgatherv(flat.data(), count, MPI_DOUBLE, all.data(), counts.data(), offs.data(), MPI_DOUBLE,
                 c.comm);
  Result out = mine;
  out.by_id.clear();
  for (std::size_t k = 0; k < all.size(); k += 5)
    out.by_id[static_cast<std::int64_t>(all[k])] = {all[k + 1], all[k + 2], all[k + 3], all[k + 4]};
  return out;
}

constexpr int steps = 200;

double max_diff(const Result& a, const Result& b) {
  double d = 0;
  for (const auto& [id, x] : a.by_id)
    for (int q = 0; q < 4; ++q) d = std::max(d, std::abs(x[q] - b.by_id.at(id)[q]));
  return d;
}

TEST(MpiCase, MatchesTheSerialRun) {
  const Comm c = Comm::world();
  nrt::State<Case> serial;
  const Result want = run(serial, steps);
  nrt::mpi::State<Case> s(c);
  const Result got = gather(c, run(s, steps));
  ASSERT_EQ(got.by_id.size(), want.by_id.size());
  const std::int64_t created_elsewhere = c.size > 1 ? 1 : 0;  // lattice shares move at once
  EXPECT_GE(nrt::mpi::sum_i64(c, s.migrated), created_elsewhere * 10) << "particles crossed";
  EXPECT_GE(nrt::mpi::sum_i64(c, s.neighbours().n_ghost()), created_elsewhere);
  EXPECT_EQ(got.t, want.t);  // dt comes from a max: exact on any rank count
  // Not zero: inside a cell the serial run visits neighbours in its history's order, the MPI run
  // by id; a pair sum's rounding differs in the last bit and the contacts amplify it a little.
  const double d = max_diff(got, want);
  EXPECT_LT(d, 1e-11) << "max |MPI - serial| over r and v";
  EXPECT_NEAR(got.E, want.E, 1e-12 * want.E);
  if (c.root()) std::printf("np %d: max |MPI - serial| = %.3g after %d steps\n", c.size, d, steps);
}

TEST(MpiCase, SameBitsOnAnyRankCountAndRun) {
  const Comm c = Comm::world();
  nrt::mpi::State<Case> s(c);
  const Result world = gather(c, run(s, steps));
  nrt::mpi::State<Case> again(c);
  const Result repeat = gather(c, run(again, steps));
  EXPECT_EQ(max_diff(world, repeat), 0.0);
  EXPECT_EQ(world.E, repeat.E);
  nrt::mpi::State<Case> alone(Comm{MPI_COMM_SELF, 0, 1});  // the same case on one rank
  const Result one = run(alone, steps);
  EXPECT_EQ(max_diff(world, one), 0.0) << "np " << c.size << " vs 1";
  EXPECT_EQ(world.E, one.E);
}

TEST(MpiCase, SameOutputFileTwice) {
  const Comm c = Comm::world();
  std::vector<std::string> paths;
  for (int k = 0; k < 2; ++k) {
    nrt::mpi::State<Case> s(c);
    run(s, 40);
    nrt::io::SnapshotView v;
    s.output_view(v);
    v.case_name = "mpi_case";
    v.time = s.t;
    v.step = s.step;
    paths.push_back(std::string(NAUT_BINARY_DIR) + "/mpi_case_np" + std::to_string(c.size) + "_" +
                    std::to_string(k) + ".h5");
    nrt::mpi::H5Series out;
    ASSERT_FALSE(out.open(c, paths.back()).has_value());
    ASSERT_FALSE(out.append(v).has_value());
  }
  auto a = nrt::mpi::read_h5_share(c, paths[0]), b = nrt::mpi::read_h5_share(c, paths[1]);
  ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(a));
  ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(b));
  const auto& x = std::get<nrt::io::Snapshot>(a);
  const auto& y = std::get<nrt::io::Snapshot>(b);
  EXPECT_EQ(x.r, y.r);
  EXPECT_EQ(x.id, y.id);
  ASSERT_EQ(x.fields.size(), y.fields.size());
  for (std::size_t f = 0; f < x.fields.size(); ++f) EXPECT_EQ(x.fields[f].data, y.fields[f].data);
}

TEST(MpiCase, NanOnOneRankStopsEveryRankWithOneMessage) {
  const Comm c = Comm::world();
  nrt::mpi::State<Case> s(c);
  const Result res = run(s, 20, 5);
  EXPECT_EQ(res.status, nrt::Status::failed);
  EXPECT_EQ(res.steps, 5);
  const int owner = s.failed_rank();
  ASSERT_GE(owner, 0);
  bool has3 = false;
  for (int i = 0; i < s.n; ++i) has3 = has3 || s.p.id[i] == 3;
  EXPECT_EQ(has3, owner == c.rank);
  EXPECT_EQ(nrt::mpi::first_failure(c, owner == s.failed_rank()), -1);  // every rank agrees
  if (c.rank == owner) {
    EXPECT_NE(s.error().find("particle id 3"), std::string::npos) << s.error();
  } else {
    EXPECT_FALSE(s.has_error());
  }
}

}  // namespace
