// Each example's README "Run" block, carried out as written in a fresh copy of its folder (with
// the real nautc, the case's own end time and output, its point generators and its plot.py),
// makes the figure the README shows: the PNG exists afterwards, and it is a PNG of the committed
// figure's size. The point generators must also reproduce the committed point files byte for byte.
// The runs take about 40 s in all on one core (the dam break's 17 s is the longest).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

/// The commands of the first code block after the README's "## Run" heading, comments removed.
std::vector<std::string> run_block(const fs::path& readme) {
  std::ifstream in(readme);
  std::vector<std::string> commands;
  std::string line;
  bool in_section = false, in_block = false;
  while (std::getline(in, line)) {
    if (!in_section) {
      in_section = line == "## Run";
    } else if (line.rfind("```", 0) == 0) {
      if (in_block) break;
      in_block = true;
    } else if (in_block) {
      const std::size_t hash = line.find(" #");
      std::string command = line.substr(0, hash);
      while (!command.empty() && command.back() == ' ') command.pop_back();
      if (!command.empty()) commands.push_back(command);
    }
  }
  return commands;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Width and height from a PNG's IHDR chunk; {0, 0} when the file is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0)
    return {0, 0};
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

/// Carries out one command of a Run block in `dir`: nautc through the tests' shared build cache,
/// the case executable on one thread (the tests run side by side), Python with the examples'
/// reader module on its path (the fresh copy has no ../tools).
Result carry_out(const fs::path& dir, const std::string& command) {
  if (command.rfind("nautc ", 0) == 0) return nautc(dir, command.substr(6));
  if (command.rfind("./", 0) == 0) return shell(dir, command + " --threads 1 --quiet");
  const std::string tools = (fs::path(EXAMPLES_DIR) / "tools").string();
  return shell(dir, "PYTHONPATH=" + quote(tools) + " MPLBACKEND=Agg " + command);
}

void makes_its_figure(const std::string& name) {
  const fs::path source = fs::path(EXAMPLES_DIR) / name;
  const std::vector<std::string> commands = run_block(source / "README.md");
  ASSERT_GE(commands.size(), 3u) << "no Run block in examples/" << name << "/README.md";
  const fs::path dir = fresh_copy(name, "figure_" + name);
  const fs::path png = dir / (name + ".png");
  fs::remove(png);                  // the committed figure; the Run block must draw it again
  std::vector<fs::path> generated;  // point files the block's generators rewrite
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".xyz") generated.push_back(e.path().filename());
  for (const std::string& command : commands) {
    const Result r = carry_out(dir, command);
    ASSERT_EQ(r.code, 0) << "examples/" << name << ": `" << command << "` failed:\n" << r.out;
  }
  for (const fs::path& file : generated)
    EXPECT_EQ(contents(dir / file), contents(source / file))
        << file << " as generated differs from the committed one";
  const std::string drawn = contents(png);
  const auto size = png_size(drawn);
  ASSERT_GT(size.first, 0u) << png << " is missing or not a PNG";
  EXPECT_GT(drawn.size(), 20000u) << "an empty figure?";
  EXPECT_EQ(size, png_size(contents(source / (name + ".png"))))
      << "the figure's size differs from the committed one";
}

TEST(Figures, ParticleDamper) {
  makes_its_figure("particle_damper");
}
TEST(Figures, CahnHilliardSphere) {
  makes_its_figure("cahn_hilliard_sphere");
}
TEST(Figures, Evacuation) {
  makes_its_figure("evacuation");
}
TEST(Figures, DamBreak2d) {
  makes_its_figure("dam_break_2d");
}
TEST(Figures, FigureEight) {
  makes_its_figure("figure_eight");
}
TEST(Figures, VortexPair) {
  makes_its_figure("vortex_pair");
}
TEST(Figures, GranularColumn) {
  makes_its_figure("granular_column");
}
TEST(Figures, LjFluid) {
  makes_its_figure("lj_fluid");
}

// Every folder under examples/ with a .ntl of its own name has a figure test above.
TEST(Figures, EveryExampleFolderIsCovered) {
  const std::string self = contents(fs::path(NAUT_SOURCE_DIR) / "tests/examples/figures_test.cpp");
  for (const auto& e : fs::directory_iterator(EXAMPLES_DIR)) {
    const std::string name = e.path().filename().string();
    if (!fs::exists(e.path() / (name + ".ntl"))) continue;
    EXPECT_NE(self.find("makes_its_figure(\"" + name + "\")"), std::string::npos)
        << "examples/" << name << " has no figure test";
  }
}

}  // namespace
