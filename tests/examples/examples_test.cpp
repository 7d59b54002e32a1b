// Every example compiles with nautc and runs a few steps with output off: the executable exits 0
// and prints its summary line with the requested number of steps and the case's particles.
#include <gtest/gtest.h>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

// Speed matters little for a few steps: portable, lightly optimised builds compile fastest.
const std::string fast = "--no-native --opt 1";

struct Example {
  std::string name;
  long particles;  // as the example's README states
  int steps;
};

void runs_a_few_steps(const Example& ex) {
  const fs::path dir = fresh_copy(ex.name, "steps_" + ex.name);
  ASSERT_TRUE(compile(dir, ex.name + ".ntl", ex.name, fast));
  const Result r = shell(
      dir, "./" + ex.name + " --format none --threads 1 --max-steps " + std::to_string(ex.steps));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto summary = parse_summary(r.out);
  ASSERT_TRUE(summary.has_value()) << "no summary line in:\n" << r.out;
  EXPECT_EQ(summary->steps, ex.steps) << r.out;
  EXPECT_EQ(summary->particles, ex.particles) << r.out;
  EXPECT_GT(summary->simulated, 0.0) << r.out;
  EXPECT_FALSE(fs::exists(dir / (ex.name + "_out"))) << "--format none wrote output";
}

TEST(Examples, ParticleDamperRuns) {
  runs_a_few_steps({"particle_damper", 567, 20});
}
TEST(Examples, CahnHilliardSphereRuns) {
  runs_a_few_steps({"cahn_hilliard_sphere", 2758, 10});
}
TEST(Examples, EvacuationRuns) {
  runs_a_few_steps({"evacuation", 1165, 20});
}
TEST(Examples, DamBreak2dRuns) {
  runs_a_few_steps({"dam_break_2d", 3393, 10});
}
TEST(Examples, FigureEightRuns) {
  runs_a_few_steps({"figure_eight", 3, 50});
}
TEST(Examples, VortexPairRuns) {
  runs_a_few_steps({"vortex_pair", 1152, 5});
}
TEST(Examples, GranularColumnRuns) {
  runs_a_few_steps({"granular_column", 1000, 20});
}
TEST(Examples, LjFluidRuns) {
  runs_a_few_steps({"lj_fluid", 864, 20});
}

// Every folder under examples/ with a .ntl of its own name is covered above.
TEST(Examples, EveryExampleFolderIsCovered) {
  const std::vector<std::string> covered = {
      "particle_damper", "cahn_hilliard_sphere", "evacuation",      "dam_break_2d",
      "figure_eight",    "vortex_pair",          "granular_column", "lj_fluid"};
  for (const auto& e : fs::directory_iterator(EXAMPLES_DIR)) {
    const std::string name = e.path().filename().string();
    if (!fs::exists(e.path() / (name + ".ntl"))) continue;
    EXPECT_NE(std::find(covered.begin(), covered.end(), name), covered.end())
        << "examples/" << name << " has no test";
  }
}

}  // namespace
