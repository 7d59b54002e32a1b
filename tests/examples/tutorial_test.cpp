// docs/tutorial.md: every ```ntl block is a complete case that passes `nautc check` without a
// diagnostic; the block with the custom pair interaction also builds and runs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

/// The contents of every fenced block opened with ```ntl, in order.
std::vector<std::string> ntl_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::istringstream in(markdown);
  std::string line, block;
  bool inside = false, ntl = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      if (!inside) {
        inside = true;
        ntl = line == "```ntl";
        block.clear();
      } else {
        inside = false;
        if (ntl) blocks.push_back(block);
      }
      continue;
    }
    if (inside) block += line + "\n";
  }
  EXPECT_FALSE(inside) << "an unclosed code block";
  return blocks;
}

std::vector<std::string> tutorial_blocks() {
  std::ifstream in(TUTORIAL_MD);
  EXPECT_TRUE(in.good()) << "cannot read " << TUTORIAL_MD;
  std::stringstream ss;
  ss << in.rdbuf();
  return ntl_blocks(ss.str());
}

/// Writes the blocks as WORK/NAME/blockK.ntl (a directory per test: ctest may run them at once).
fs::path write_blocks(const std::vector<std::string>& blocks, const std::string& name) {
  const fs::path dir = fs::path(EXAMPLES_WORK) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (std::size_t k = 0; k < blocks.size(); ++k)
    std::ofstream(dir / ("block" + std::to_string(k + 1) + ".ntl")) << blocks[k];
  return dir;
}

TEST(TutorialCases, ExtractsTheBlocks) {
  const auto blocks = ntl_blocks("text\n```ntl\na\nb\n```\n```sh\nc\n```\n```ntl\nd\n```\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0], "a\nb\n");
  EXPECT_EQ(blocks[1], "d\n");
}

TEST(TutorialCases, EveryBlockPassesNautcCheckCleanly) {
  const auto blocks = tutorial_blocks();
  ASSERT_GE(blocks.size(), 3u) << "the ball, the column and the two-size column";
  const fs::path dir = write_blocks(blocks, "tutorial_check");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::string file = "block" + std::to_string(k + 1) + ".ntl";
    const Result r = nautc(dir, "check " + file);
    EXPECT_EQ(r.code, 0) << "tutorial block " << k + 1 << ":\n" << blocks[k] << r.out;
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << "tutorial block " << k + 1 << ":\n"
                                                        << r.out;
  }
}

TEST(TutorialCases, TheCustomPairInteractionRuns) {
  const auto blocks = tutorial_blocks();
  std::size_t pick = blocks.size();
  for (std::size_t k = 0; k < blocks.size(); ++k)
    if (blocks[k].find("pair contact") != std::string::npos) {
      pick = k;
      break;
    }
  ASSERT_LT(pick, blocks.size()) << "no block defines `pair contact`";
  const fs::path dir = write_blocks(blocks, "tutorial_run");
  const std::string file = "block" + std::to_string(pick + 1) + ".ntl";
  ASSERT_TRUE(compile(dir, file, "column", "--no-native --opt 1"));
  const Result r = shell(dir, "./column --format none --threads 1 --end-time 0.2");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto summary = parse_summary(r.out);
  ASSERT_TRUE(summary.has_value()) << r.out;
  EXPECT_EQ(summary->particles, 75) << "a 5 x 15 column";
  EXPECT_NEAR(summary->simulated, 0.2, 1e-9);
  EXPECT_NEAR(static_cast<double>(summary->steps), 2000, 1);
}

}  // namespace
