// The half all-pairs loop end to end (nautc builds cases/half_gravity.ntl twice: as it comes,
// with each pair once, and with --no-half): the generated C++ uses nrt::half_pairs only in the
// first; 1 and 2 threads and a restart give the same bits; the results equal the full loop's to
// 1e-12 relative; the forces sum to zero to rounding (Newton's third law, pair by pair).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "case_run.hpp"
#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;

const std::string work = HALF_WORK;

using naut::test::slurp;
int run(const std::string& cmd, std::string* err = nullptr) {
  return naut::test::run_in(work, cmd, err);
}
nrt::io::Snapshot read(const std::string& path) {
  return naut::test::read_in(work, path);
}

class HalfE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    fs::copy(HALF_CASE, work + "/half_gravity.ntl");
    // the build cache outlives the work directory: the suite's other test processes hit it
    const std::string nautc = std::string("XDG_CACHE_HOME='") + work + "_cache' '" NAUTC_PATH "'";
    std::string err;
    built_ = run(nautc + " half_gravity.ntl -o half --emit-cpp half.cpp --no-native --opt 1",
                 &err) == 0 &&
             run(nautc +
                     " half_gravity.ntl -o full --no-half --emit-cpp full.cpp --no-native "
                     "--opt 1",
                 &err) == 0;
    if (!built_) ADD_FAILURE() << err;
  }
  void SetUp() override { ASSERT_TRUE(built_); }
  static bool built_;
};
bool HalfE2E::built_ = false;

TEST_F(HalfE2E, OnlyTheDefaultBuildVisitsEachPairOnce) {
  const std::string half = slurp(work + "/half.cpp"), full = slurp(work + "/full.cpp");
  EXPECT_NE(half.find("nrt::half_pairs(n,"), std::string::npos);
  EXPECT_NE(half.find("Q.sub_at(H"), std::string::npos);  // the force: antisymmetric
  EXPECT_NE(half.find("Q.add_at(H"), std::string::npos);  // the potential: symmetric
  EXPECT_EQ(full.find("nrt::half_pairs"), std::string::npos);
  EXPECT_NE(full.find("nrt::for_each_other(i, n,"), std::string::npos);
}

TEST_F(HalfE2E, ThreadsAndRestartGiveTheSameBits) {
  ASSERT_EQ(run("./half --quiet --out one --threads 1"), 0);
  ASSERT_EQ(run("./half --quiet --out two --threads 2"), 0);
  std::string err;
  ASSERT_EQ(run("./half --quiet --out again --threads 2 --restart one/step_000001.vtk", &err), 0)
      << err;
  for (const char* f : {"step_000002.vtk", "step_000003.vtk"}) {
    const std::string one = slurp(work + "/one/" + f);
    ASSERT_FALSE(one.empty()) << f;
    EXPECT_TRUE(one == slurp(work + "/two/" + f)) << f << ": 1 and 2 threads differ";
    EXPECT_TRUE(one == slurp(work + "/again/" + f)) << f << ": the restart differs";
  }
}

using naut::test::relative_difference;

TEST_F(HalfE2E, EqualsTheFullLoopToRoundingAndConservesMomentum) {
  ASSERT_EQ(run("./half --quiet --out h --threads 2"), 0);
  ASSERT_EQ(run("./full --quiet --out f --threads 2"), 0);
  for (const char* name : {"step_000001.vtk", "step_000003.vtk"}) {
    const auto h = read(std::string("h/") + name), f = read(std::string("f/") + name);
    ASSERT_EQ(h.n, 1000u);
    ASSERT_EQ(h.n, f.n);
    ASSERT_TRUE(std::equal(h.id.begin(), h.id.end(), f.id.begin()));  // same order: no sorting
    for (const char* field : {"f", "phi", "v"})
      EXPECT_LT(relative_difference(h.find_field(field), f.find_field(field)), 1e-12)
          << name << ": " << field;
    const auto* F = h.find_global("F");
    const auto* Fa = h.find_global("Fa");
    ASSERT_TRUE(F && Fa);
    EXPECT_GT(Fa->value[0], 100.0);
    for (int c = 0; c < 3;
         ++c)  // each pair's two terms cancel exactly; the rest is the sum's rounding
      EXPECT_LT(std::abs(F->value[c]), 1e-13 * Fa->value[0]) << name << " F[" << c << "]";
    const auto* Ep = h.find_global("Ep");
    const auto* Epf = f.find_global("Ep");
    ASSERT_TRUE(Ep && Epf);
    EXPECT_NEAR(Ep->value[0], Epf->value[0], 1e-12 * std::abs(Epf->value[0]));
  }
}

}  // namespace
