// Collective HDF5 output: the serial reader reads it back (same layout), shares for a restart
// partition the particles on any rank count, an empty output works, the .xdmf lists the groups.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <numeric>
#include <sstream>

#include "nrt/mpi/io.hpp"
#include "test_case.hpp"

namespace {

using nrt::mpi::Comm;

std::string out_path(const Comm& c, const char* stem) {
  return std::string(NAUT_BINARY_DIR) + "/mpi_io_" + stem + "_np" + std::to_string(c.size) + ".h5";
}

nrt::Domain<2> domain() {
  nrt::Domain<2> d;
  d.max = nrt::Vec<2>{{0.3, 0.2}};
  d.cell = nrt::Vec<2>::splat(0.02);
  d.boundary[0] = nrt::Boundary::periodic;
  d.boundary[1] = nrt::Boundary::symmetric;
  return d;
}

void check_with_serial_reader(const std::string& path, std::int64_t total);
void check_shares(const Comm& c, const std::string& path, std::int64_t total, std::int64_t next_id);

TEST(ParallelH5, SerialReaderSeesEveryParticle) {
  const Comm c = Comm::world();
  using Case = mpitest::TestCase<2>;
  nrt::mpi::State<Case> s(c);
  s.setup(mpitest::info_of(domain()));
  mpitest::fill(s, domain(), 0.011, 0.3);
  s.neighbours();  // migrate to the owners: the output is in rank order, not creation order
  s.g.dt = 0.25;
  nrt::io::SnapshotView v;
  s.output_view(v);
  v.case_name = "mpi_io";
  v.time = 1.5;
  v.step = 7;
  v.output_index = 3;
  nrt::io::Global g;
  g.name = "next_id";
  g.value[0] = static_cast<double>(s.next_id);
  v.state.push_back(g);
  const std::string path = out_path(c, "series");
  nrt::mpi::H5Series series;
  ASSERT_FALSE(series.open(c, path).has_value());
  ASSERT_FALSE(series.append(v).has_value());
  v.output_index = 4;
  v.time = 2.0;
  ASSERT_FALSE(series.append(v).has_value());
  const std::int64_t total = s.total();
  MPI_Barrier(c.comm);
  if (c.root()) check_with_serial_reader(path, total);
  check_shares(c, path, total, s.next_id);
}

void check_with_serial_reader(const std::string& path, std::int64_t total) {
  {
    auto got = nrt::io::read_snapshot(path + ":step_000003");
    ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(got))
        << std::get<nrt::io::Error>(got).message;
    const auto& snap = std::get<nrt::io::Snapshot>(got);
    EXPECT_EQ(static_cast<std::int64_t>(snap.n), total);
    EXPECT_EQ(snap.time, 1.5);
    EXPECT_EQ(snap.step, 7);
    ASSERT_NE(snap.find_global("dt"), nullptr);
    EXPECT_EQ(snap.find_global("dt")->value[0], 0.25);
    const auto* w = snap.find_field("w");
    const auto* vv = snap.find_field("v");
    ASSERT_NE(w, nullptr);
    ASSERT_NE(vv, nullptr);
    std::vector<int> seen(snap.n, 0);
    for (std::size_t k = 0; k < snap.n; ++k) {
      ASSERT_GE(snap.id[k], 0);
      ASSERT_LT(snap.id[k], total);
      ++seen[snap.id[k]];
      EXPECT_EQ(w->data[k], 1.0 + static_cast<double>(snap.id[k]));
      EXPECT_EQ(vv->data[2 * k + 1], mpitest::v_of<2>(snap.id[k])[1]);
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), total);
    std::ifstream x(path.substr(0, path.size() - 3) + ".xdmf");
    std::stringstream text;
    text << x.rdbuf();
    EXPECT_NE(text.str().find("step_000003/r"), std::string::npos);
    EXPECT_NE(text.str().find("step_000004/w"), std::string::npos);
    EXPECT_NE(text.str().find("vertices_" + std::to_string(total)), std::string::npos);
  }
}

void check_shares(const Comm& c, const std::string& path, std::int64_t total,
                  std::int64_t next_id) {
  using Case = mpitest::TestCase<2>;
  // Shares: contiguous slices whose union is the file, the last group by default.
  auto share = nrt::mpi::read_h5_share(c, path);
  ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(share));
  const auto& mine = std::get<nrt::io::Snapshot>(share);
  EXPECT_EQ(mine.time, 2.0);
  EXPECT_EQ(nrt::mpi::sum_i64(c, static_cast<std::int64_t>(mine.n)), total);
  std::int64_t id_sum = 0;
  for (std::int64_t id : mine.id) id_sum += id;
  EXPECT_EQ(nrt::mpi::sum_i64(c, id_sum), total * (total - 1) / 2);
  // Another rank count reads the same file: each rank alone gets every particle.
  auto whole = nrt::mpi::read_h5_share(Comm{MPI_COMM_SELF, 0, 1}, path);
  ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(whole));
  EXPECT_EQ(static_cast<std::int64_t>(std::get<nrt::io::Snapshot>(whole).n), total);
  // Restart from the share into a fresh state: every particle back with its fields.
  nrt::mpi::State<Case> back(c);
  back.setup(mpitest::info_of(domain()));
  EXPECT_EQ(back.restore(mine), "");
  back.neighbours();
  EXPECT_EQ(back.total(), total);
  EXPECT_EQ(back.g.dt, 0.25);
  EXPECT_EQ(back.next_id, next_id);
  for (int i = 0; i < back.n; ++i) EXPECT_EQ(back.p.w[i], 1.0 + static_cast<double>(back.p.id[i]));
}

TEST(ParallelH5, NoParticlesAtAll) {
  const Comm c = Comm::world();
  using Case = mpitest::TestCase<2>;
  nrt::mpi::State<Case> s(c);
  s.setup(mpitest::info_of(domain()));
  nrt::io::SnapshotView v;
  s.output_view(v);
  v.case_name = "empty";
  const std::string path = out_path(c, "empty");
  nrt::mpi::H5Series series;
  ASSERT_FALSE(series.open(c, path).has_value());
  ASSERT_FALSE(series.append(v).has_value());
  MPI_Barrier(c.comm);
  if (c.root()) {
    auto got = nrt::io::read_snapshot(path);
    ASSERT_TRUE(std::holds_alternative<nrt::io::Snapshot>(got));
    EXPECT_EQ(std::get<nrt::io::Snapshot>(got).n, 0u);
  }
}

TEST(ParallelH5, ErrorsReachEveryRank) {
  const Comm c = Comm::world();
  nrt::mpi::H5Series series;
  const auto e = series.open(c, "/nonexistent-dir/x.h5");
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->message.find("rank 0"), std::string::npos) << e->message;
  auto r = nrt::mpi::read_h5_share(c, "/nonexistent-dir/x.h5");
  EXPECT_TRUE(std::holds_alternative<nrt::io::Error>(r));
}

}  // namespace

namespace {

TEST(ParallelH5, PointFileIsSharedOut) {
  const Comm c = Comm::world();
  using Case = mpitest::TestCase<2>;
  const std::string path =
      std::string(NAUT_BINARY_DIR) + "/mpi_points_np" + std::to_string(c.size) + ".xyz";
  if (c.root()) {
    std::ofstream f(path);
    f.precision(17);
    for (int k = 0; k < 37; ++k) f << 0.005 + 0.008 * k << ' ' << 0.1 << '\n';
  }
  MPI_Barrier(c.comm);
  nrt::mpi::State<Case> s(c);
  s.setup(mpitest::info_of(domain()));
  s.add_lattice(nrt::Vec<2>{}, nrt::Vec<2>{{0.3, 0.02}}, nrt::Vec<2>::splat(0.01), 1);  // 60
  const nrt::Range rg = s.add_points(path.c_str(), 2);
  EXPECT_EQ(nrt::mpi::sum_i64(c, rg.end - rg.begin), 37);
  EXPECT_EQ(s.total(), 97);
  EXPECT_EQ(s.next_id, 97);
  EXPECT_EQ(nrt::mpi::sum_i64(c, s.removed), 0);
  std::int64_t ids = 0;
  for (int i = 0; i < s.n; ++i) ids += s.p.id[i];
  EXPECT_EQ(nrt::mpi::sum_i64(c, ids), 97 * 96 / 2);
  for (int i = rg.begin; i < rg.end; ++i) {
    EXPECT_EQ(s.p.gid[i], 2);
    EXPECT_EQ(s.p.r[i][0], 0.005 + 0.008 * static_cast<double>(s.p.id[i] - 60));
  }
}

}  // namespace
