// Pair invariants end to end (codegen/invariants.cpp; nautc builds cases/invariants.ntl): the
// terms of a pair body that read only j are computed once per particle, and the results are
// the same bits as computing them per pair (--no-invariants), over the cells and over a Verlet
// list, with mirror ghosts (which flip the vector term) and periodic images.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "case_run.hpp"

namespace {

namespace fs = std::filesystem;

const std::string work = INVARIANTS_WORK;

using naut::test::slurp;
int run(const std::string& cmd, std::string* err = nullptr) {
  return naut::test::run_in(work, cmd, err);
}

/// The two forms of the case: `cell = R` (no skin: the passes scan the cells) and `cell = 0.27`
/// (a skin: a Verlet list kept across steps).
const char* const forms[] = {"cells", "verlet"};

class InvariantsE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    const std::string text = slurp(INVARIANTS_CASE);
    std::ofstream(work + "/cells.ntl") << text;
    std::ofstream(work + "/verlet.ntl")
        << std::regex_replace(text, std::regex("cell     = R"), "cell     = 0.27");
    const std::string nautc = std::string("XDG_CACHE_HOME='") + work + "/cache' '" NAUTC_PATH "'";
    std::string err;
    built_ = true;
    for (const std::string f : forms) {
      built_ =
          built_ && run(nautc + " " + f + ".ntl --emit-cpp " + f + ".cpp --no-line", &err) == 0 &&
          run(nautc + " " + f + ".ntl -o " + f + " --no-native --opt 1", &err) == 0 &&
          run(nautc + " " + f + ".ntl -o " + f + "_per_pair --no-invariants --no-native --opt 1",
              &err) == 0;
    }
    if (!built_) ADD_FAILURE() << err;
  }
  void SetUp() override { ASSERT_TRUE(built_); }
  static bool built_;
};
bool InvariantsE2E::built_ = false;

TEST_F(InvariantsE2E, OnlyTheTermsOfJAloneAreComputedOncePerParticle) {
  for (const std::string f : forms) {
    const std::string cpp = slurp(work + "/" + f + ".cpp");
    SCOPED_TRACE(f);
    EXPECT_NE(cpp.find("S.td0[j] = (P.f_p[j] / nrt::ipow(P.f_rho[j], 2));"), std::string::npos);
    EXPECT_NE(cpp.find("S.td1[j] = (P.f_m[j] / P.f_rho[j]);"), std::string::npos);
    EXPECT_NE(cpp.find("S.tv0[j] = (P.f_v[j] / P.f_rho[j]);"), std::string::npos);
    EXPECT_NE(cpp.find("S.td2[j] = nrt::sqrt(P.f_m[j]);"), std::string::npos);
    EXPECT_NE(cpp.find("(T0[i] + T0[j])"), std::string::npos);  // the twin at i reads the array
    // mixed or pair-dependent terms stay in the pair body
    EXPECT_NE(cpp.find("(P.f_m[j] / P.f_rho[i])"), std::string::npos);
    EXPECT_NE(cpp.find("(1.0 - (d_ij / c_R))"), std::string::npos);
    EXPECT_EQ(cpp.find("S.td3"), std::string::npos);
    EXPECT_EQ(cpp.find("P.f_p[j] / nrt::ipow(P.f_rho[j], 2)) +"), std::string::npos);
  }
  EXPECT_NE(slurp(work + "/verlet.cpp").find("VL.prepare"), std::string::npos);
  EXPECT_EQ(slurp(work + "/cells.cpp").find("VL.prepare"), std::string::npos);
}

TEST_F(InvariantsE2E, GivesTheSameBitsAsComputingThemPerPair) {
  for (const std::string f : forms) {
    SCOPED_TRACE(f);
    for (const char* threads : {"1", "2"}) {
      std::string err;
      ASSERT_EQ(
          run("./" + f + " --quiet --out " + f + "_a" + threads + " --threads " + threads, &err), 0)
          << err;
      ASSERT_EQ(
          run("./" + f + "_per_pair --quiet --out " + f + "_b" + threads + " --threads " + threads,
              &err),
          0)
          << err;
      for (const char* out : {"step_000001.vtk", "step_000002.vtk"}) {
        const std::string a = slurp(work + "/" + f + "_a" + threads + "/" + out);
        ASSERT_GT(a.size(), 1000u) << out;
        EXPECT_TRUE(a == slurp(work + "/" + f + "_b" + threads + "/" + out)) << out;
      }
    }
  }
}

}  // namespace
