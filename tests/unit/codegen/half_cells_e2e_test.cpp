// Neighbour passes that visit each pair once, end to end (nrt/half_cells.hpp): nautc builds
// cases/half_cells.ntl and a variant with a second, lopsided pass (so the Verlet list stays
// full), each as it comes and with --no-half. The generated C++ visits each pair once only
// where it should; 1 and 2 threads and a restart give the same bits; the results equal the full
// loop's to 1e-12 relative; the forces sum to zero along the axes without mirrors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "case_run.hpp"
#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;

const std::string work = HALF_CELLS_WORK;

using naut::test::slurp;
int run(const std::string& cmd, std::string* err = nullptr) {
  return naut::test::run_in(work, cmd, err);
}
nrt::io::Snapshot read(const std::string& path) {
  return naut::test::read_in(work, path);
}

/// The case with a lopsided pass after the position update: m[j] + 2 m[i] is neither
/// symmetric nor a product of one-sided factors.
std::string mixed_variant(std::string text) {
  const std::string step = "step {\n";
  const std::string pair =
      "pair lopsided(m) within 2 * R {\n  sum (m[j] + 2 * m[i]) * (2 * R - d_ij)\n}\n\n";
  text.insert(text.find(step), pair);
  const std::string last = "  Ep = sum(phi) / 2\n";
  text.insert(text.find(last) + last.size(), "  spread: w = lopsided(m)\n");
  const std::string fields = "field phi = 0\n";
  text.insert(text.find(fields) + fields.size(), "field w   = 0\n");
  return text;
}

class HalfCellsE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    fs::copy(HALF_CELLS_CASE, work + "/half_cells.ntl");
    std::ofstream(work + "/mixed.ntl") << mixed_variant(slurp(HALF_CELLS_CASE));
    const std::string nautc = std::string("XDG_CACHE_HOME='") + work + "_cache' '" NAUTC_PATH "'";
    const std::string flags = " --no-native --opt 1";
    std::string err;
    built_ = true;
    for (const char* c :
         {"half_cells.ntl -o half --emit-cpp half.cpp",
          "half_cells.ntl -o full --no-half --emit-cpp full.cpp",
          "mixed.ntl -o mixed --emit-cpp mixed.cpp", "mixed.ntl -o mixed_full --no-half"}) {
      if (run(nautc + " " + c + flags, &err) != 0) {
        built_ = false;
        ADD_FAILURE() << c << ": " << err;
      }
    }
  }
  void SetUp() override { ASSERT_TRUE(built_); }
  static bool built_;
};
bool HalfCellsE2E::built_ = false;

TEST_F(HalfCellsE2E, EachPairOnceOnlyWhereProved) {
  const std::string half = slurp(work + "/half.cpp"), full = slurp(work + "/full.cpp");
  const std::string mixed = slurp(work + "/mixed.cpp");
  EXPECT_NE(half.find("nrt::half_cells(L, n,"), std::string::npos);
  EXPECT_NE(half.find("reach_max, false, true);"), std::string::npos);  // the half list
  EXPECT_NE(half.find("H0[j] -= t0;"), std::string::npos);              // the force
  EXPECT_NE(half.find("H1[j] += t1;"), std::string::npos);              // the energy
  EXPECT_EQ(half.find("if (j <= i) continue;"), std::string::npos);
  EXPECT_NE(half.find("the factors seen from i"), std::string::npos);       // smooth: m[j] / m[i]
  EXPECT_NE(half.find("needed only where this holds"), std::string::npos);  // where m > 1
  EXPECT_EQ(full.find("nrt::half_cells"), std::string::npos);
  EXPECT_EQ(full.find("reach_max, false, true);"), std::string::npos);
  // the lopsided pass keeps the full list; the proved pass skips the entries j <= i
  EXPECT_NE(mixed.find("nrt::half_cells(L, n,"), std::string::npos);
  EXPECT_NE(mixed.find("if (j <= i) continue;"), std::string::npos);
  EXPECT_EQ(mixed.find("reach_max, false, true);"), std::string::npos);
}

TEST_F(HalfCellsE2E, ThreadsAndRestartGiveTheSameBits) {
  for (const std::string exe : {"half", "mixed"}) {
    ASSERT_EQ(run("./" + exe + " --quiet --out " + exe + "1 --threads 1"), 0);
    ASSERT_EQ(run("./" + exe + " --quiet --out " + exe + "2 --threads 2"), 0);
    std::string err;
    ASSERT_EQ(run("./" + exe + " --quiet --out " + exe + "r --threads 2 --restart " + exe +
                      "1/step_000001.vtk",
                  &err),
              0)
        << err;
    for (const char* f : {"step_000002.vtk", "step_000003.vtk"}) {
      const std::string one = slurp(work + "/" + exe + "1/" + f);
      ASSERT_FALSE(one.empty()) << exe << " " << f;
      EXPECT_TRUE(one == slurp(work + "/" + exe + "2/" + f)) << exe << " " << f << ": threads";
      EXPECT_TRUE(one == slurp(work + "/" + exe + "r/" + f)) << exe << " " << f << ": restart";
    }
  }
}

using naut::test::relative_difference;

TEST_F(HalfCellsE2E, EqualsTheFullLoopToRoundingAndConservesMomentum) {
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"half", "full"},
                             std::pair<std::string, std::string>{"mixed", "mixed_full"}}) {
    ASSERT_EQ(run("./" + a + " --quiet --out " + a + "_c --threads 2"), 0);
    ASSERT_EQ(run("./" + b + " --quiet --out " + b + "_c --threads 2"), 0);
    for (const char* name : {"step_000001.vtk", "step_000003.vtk"}) {
      const auto h = read(a + "_c/" + name), f = read(b + "_c/" + name);
      ASSERT_EQ(h.n, 3375u);
      ASSERT_EQ(h.n, f.n);
      ASSERT_TRUE(std::equal(h.id.begin(), h.id.end(), f.id.begin())) << a << " " << name;
      for (const char* field : {"f", "phi", "v", "u", "Gv"})
        EXPECT_LT(relative_difference(h.find_field(field), f.find_field(field)), 1e-12)
            << a << " " << name << ": " << field;
      if (a == "mixed") {
        EXPECT_LT(relative_difference(h.find_field("w"), f.find_field("w")), 1e-12) << name;
      }
      const auto* F = h.find_global("F");
      const auto* Fa = h.find_global("Fa");
      ASSERT_TRUE(F && Fa);
      EXPECT_GT(Fa->value[0], 100.0);
      // periodic x and cut-off z: each pair's two terms cancel; y has the mirrors' forces
      for (const int c : {0, 2})
        EXPECT_LT(std::abs(F->value[c]), 1e-12 * Fa->value[0]) << a << " " << name << " F" << c;
      const auto* Ep = h.find_global("Ep");
      const auto* Epf = f.find_global("Ep");
      ASSERT_TRUE(Ep && Epf);
      EXPECT_NEAR(Ep->value[0], Epf->value[0], 1e-12 * std::abs(Epf->value[0]));
    }
  }
}

}  // namespace
