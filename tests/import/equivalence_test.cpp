// An imported XML form and a hand-written .ntl of the same physics give the same output:
// `nautc import equiv/heat.xml`, build both cases with the real nautc, run both, and compare
// every output file byte for byte (only the VTK title line, which names the case, and the
// .pvd's name differ). Needs NAUTC and EQUIV_DIR (compile definitions).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

int shell(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

fs::path fresh_dir(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("naut_equiv_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Builds CASE.ntl into DIR/exe and runs it into DIR/out; returns the log on failure.
bool build_and_run(const fs::path& ntl, const fs::path& dir, std::string& log) {
  fs::create_directories(dir);
  std::string cmd = std::string("\"") + NAUTC + "\" \"" + ntl.string() + "\" -o \"" +
                    (dir / "exe").string() + "\"";
  if (shell(cmd, log) != 0) return false;
  cmd = "\"" + (dir / "exe").string() + "\" --quiet --threads 1 --out \"" + (dir / "out").string() +
        "\"";
  return shell(cmd, log) == 0;
}

}  // namespace

TEST(ImportEquivalence, ImportedHeatPlateGivesTheHandWrittenOutput) {
  const fs::path src(EQUIV_DIR);
  fs::path dir = fresh_dir("heat");
  std::string log;
  std::string cmd = std::string("\"") + NAUTC + "\" import \"" + (src / "heat.xml").string() +
                    "\" -o \"" + (dir / "imported.ntl").string() + "\"";
  ASSERT_EQ(shell(cmd, log), 0) << log;
  ASSERT_TRUE(build_and_run(dir / "imported.ntl", dir / "imp", log)) << log;
  ASSERT_TRUE(build_and_run(src / "heat.ntl", dir / "hand", log)) << log;

  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir / "hand" / "out"))
    if (entry.path().extension() == ".vtk") files.push_back(entry.path().filename());
  ASSERT_EQ(files.size(), 6u) << "outputs at t = 0, 0.01, ..., 0.05";
  for (const auto& name : files) {
    auto hand = lines_of(dir / "hand" / "out" / name);
    auto imp = lines_of(dir / "imp" / "out" / name);
    ASSERT_EQ(hand.size(), imp.size()) << name;
    ASSERT_GT(hand.size(), 2u) << name;
    EXPECT_EQ(hand[1], "nauticle case heat");
    EXPECT_EQ(imp[1], "nauticle case imported");
    for (std::size_t k = 2; k < hand.size(); ++k)
      ASSERT_EQ(hand[k], imp[k]) << name << " line " << k + 1;
  }
  fs::remove_all(dir);
}
