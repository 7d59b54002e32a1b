// The Verlet list end to end (nautc builds cases/verlet.ntl, the executable runs): the list is
// kept across steps, a restart from an output equals the uninterrupted run bit for bit, 1 and 2
// threads write identical files, and the results match the reference form (--no-fusion: every
// pass scans its cells every step) to rounding, so no pair is missed between rebuilds.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "case_run.hpp"
#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;

const std::string work = VERLET_WORK;

using naut::test::slurp;
int run(const std::string& cmd, std::string* err = nullptr) {
  return naut::test::run_in(work, cmd, err);
}
nrt::io::Snapshot read(const std::string& path) {
  return naut::test::read_in(work, path);
}

class VerletE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    fs::copy(VERLET_CASE, work + "/verlet.ntl");
    const std::string nautc = std::string("XDG_CACHE_HOME='") + work + "/cache' '" NAUTC_PATH "'";
    std::string err;
    built_ = run(nautc + " verlet.ntl -o verlet --no-native --opt 1", &err) == 0 &&
             run(nautc + " verlet.ntl -o plain --no-fusion --no-native --opt 1", &err) == 0;
    if (!built_) ADD_FAILURE() << err;
  }
  void SetUp() override { ASSERT_TRUE(built_); }
  static bool built_;
};
bool VerletE2E::built_ = false;

TEST_F(VerletE2E, TheListIsKeptForSeveralSteps) {
  std::string err;
  ASSERT_EQ(run("NRT_PROFILE=1 ./verlet --quiet --format none --threads 1", &err), 0) << err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("rebuild [0-9.]+ s \\(([0-9]+) x"))) << err;
  const int rebuilds = std::stoi(m[1]);
  EXPECT_GE(rebuilds, 2);   // the grains move: the list is rebuilt now and then ...
  EXPECT_LE(rebuilds, 45);  // ... but not after every one of the 90 position updates
}

TEST_F(VerletE2E, RestartAndThreadCountGiveTheSameBits) {
  ASSERT_EQ(run("./verlet --quiet --out full --threads 1"), 0);
  ASSERT_EQ(run("./verlet --quiet --out two --threads 2"), 0);
  std::string err;
  ASSERT_EQ(run("./verlet --quiet --out again --threads 2 --restart full/step_000001.vtk", &err), 0)
      << err;
  for (const char* f : {"step_000002.vtk", "step_000003.vtk"}) {
    const std::string full = slurp(work + "/full/" + f);
    ASSERT_FALSE(full.empty()) << f;
    EXPECT_TRUE(full == slurp(work + "/two/" + f)) << f << ": 1 and 2 threads differ";
    EXPECT_TRUE(full == slurp(work + "/again/" + f)) << f << ": the restart differs";
  }
}

// An output without the list's reference positions (here of the --no-fusion build, which has no
// list) restarts the Verlet build: its list starts afresh from r, as at t = 0.
TEST_F(VerletE2E, RestartsFromAnOutputWithoutTheListsPositions) {
  ASSERT_EQ(run("./plain --quiet --out plain_out --threads 1"), 0);
  const auto start = read("plain_out/step_000001.vtk");
  ASSERT_EQ(start.find_field("nrt.list_r"), nullptr);
  std::string err;
  ASSERT_EQ(run("./verlet --quiet --out from_plain --threads 1 --restart plain_out/step_000001.vtk",
                &err),
            0)
      << err;
  const auto a = read("from_plain/step_000003.vtk"), b = read("plain_out/step_000003.vtk");
  ASSERT_EQ(a.n, b.n);
  ASSERT_GT(a.n, 0u);
  EXPECT_NE(a.find_field("nrt.list_r"), nullptr);
  double worst = 0.0;  // the same grains, in any order: compare by id
  for (std::size_t k = 0; k < b.n; ++k)
    for (std::size_t q = 0; q < a.n; ++q)
      if (a.id[q] == b.id[k])
        for (int c = 0; c < a.dim; ++c)
          worst = std::max(worst, std::abs(a.r[q * a.dim + c] - b.r[k * b.dim + c]));
  EXPECT_LT(worst, 1e-9);
}

TEST_F(VerletE2E, MatchesScanningTheCellsEveryStep) {
  ASSERT_EQ(run("./verlet --quiet --out v --threads 1"), 0);
  ASSERT_EQ(run("./plain --quiet --out p --threads 1"), 0);
  const auto a = read("v/step_000003.vtk"), b = read("p/step_000003.vtk");
  ASSERT_EQ(a.n, b.n);
  ASSERT_GT(a.n, 0u);
  std::vector<double> by_id(a.r.size());  // the plain run's positions in the Verlet run's order
  for (std::size_t k = 0; k < b.n; ++k)
    for (std::size_t q = 0; q < a.n; ++q)
      if (a.id[q] == b.id[k])
        for (int c = 0; c < a.dim; ++c) by_id[q * a.dim + c] = b.r[k * b.dim + c];
  double worst = 0.0;
  for (std::size_t k = 0; k < a.r.size(); ++k) worst = std::max(worst, std::abs(a.r[k] - by_id[k]));
  EXPECT_LT(worst, 1e-9);  // a missed contact would move a grain by ~1e-3 here
}

}  // namespace
