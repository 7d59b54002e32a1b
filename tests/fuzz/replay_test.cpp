// Replays every input in tests/fuzz/regressions/<target>/ (the crashes, hangs and sanitizer
// reports the fuzzers found, kept after the fix) and a sample of the seed inputs through the same
// entry points the libFuzzer targets use, in the ordinary build. Each must return normally.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int naut_fuzz_ntl(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_xml(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_points(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_snapshot(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;
using Target = int (*)(const std::uint8_t*, std::size_t);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int replay(const std::string& name, Target fn) {
  int n = 0;
  const fs::path dir = fs::path(NAUT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / name;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    const std::string bytes = slurp(e.path());
    SCOPED_TRACE(e.path().string());
    EXPECT_GE(fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), -1);
    ++n;
  }
  return n;
}

int feed(Target fn, const std::string& bytes) {
  return fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzRegressions, FrontEndInputs) {
  EXPECT_GT(replay("ntl", naut_fuzz_ntl), 0);
}
TEST(FuzzRegressions, XmlInputs) {
  EXPECT_GT(replay("xml", naut_fuzz_xml), 0);
}
TEST(FuzzRegressions, PointFileInputs) {
  EXPECT_GT(replay("points", naut_fuzz_points), 0);
}
TEST(FuzzRegressions, SnapshotInputs) {
  EXPECT_GT(replay("snapshot", naut_fuzz_snapshot), 0);
}

TEST(FuzzRegressions, ExamplesGoThroughTheFrontEnd) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(NAUT_SOURCE_DIR) / "examples")) {
    const auto ext = e.path().extension();
    if (ext == ".ntl") {
      EXPECT_EQ(feed(naut_fuzz_ntl, slurp(e.path())), 0);
      ++n;
    }
    if (ext == ".xml") {
      EXPECT_EQ(feed(naut_fuzz_xml, slurp(e.path())), 0);
      ++n;
    }
  }
  EXPECT_GT(n, 5);
}

}  // namespace
