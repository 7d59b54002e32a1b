// Diagnostic goldens (see CMakeLists.txt). Paths are printed relative to the source tree
// (tests/golden/diag/x.ntl): the test runs from NAUT_SOURCE_DIR. Modules that cases `use`
// live in tests/golden/diag/modules/ (searched after the case's own directory).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diag/diagnostics.hpp"
#include "parse/parse.hpp"
#include "sema/sema.hpp"

namespace fs = std::filesystem;

namespace {

const char* const kDir = "tests/golden/diag";

std::vector<std::string> golden_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(NAUT_SOURCE_DIR) / kDir, ec))
    if (e.is_regular_file() && e.path().extension() == ".ntl")
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Parses and analyses one golden case; returns the rendered diagnostics. Sema runs only on a
/// case that parsed cleanly (a dropped statement would cause follow-on errors).
std::string diagnose(const std::string& name, bool& clean) {
  const std::string rel = std::string(kDir) + "/" + name + ".ntl";
  naut::SourceManager sources;
  naut::Diagnostics diags(sources);
  const auto file = sources.add(rel, read(rel));
  naut::ast::Program program;
  program.modules.push_back(naut::parse_module(file, diags));
  program.modules.back().name = name;
  clean = !diags.has_errors();
  if (clean) {
    naut::SemaOptions opts;
    opts.case_dir = kDir;
    opts.module_dirs = {std::string(kDir) + "/modules"};
    clean = naut::analyze(program, sources, diags, opts);
  }
  return diags.render();
}

class GoldenDiag : public testing::TestWithParam<std::string> {};

TEST_P(GoldenDiag, RendersExpectedDiagnostics) {
  fs::current_path(NAUT_SOURCE_DIR);
  const std::string name = GetParam();
  bool clean = false;
  const std::string actual = diagnose(name, clean);
  const fs::path expected_path = fs::path(kDir) / (name + ".expected");
  const char* update = std::getenv("NAUT_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(expected_path, std::ios::binary) << actual;
    GTEST_SKIP() << "updated " << expected_path.string();
  }
  ASSERT_TRUE(fs::exists(expected_path))
      << "missing " << expected_path.string() << " (run with NAUT_UPDATE_GOLDEN=1); output:\n"
      << actual;
  const std::string expected = read(expected_path);
  EXPECT_EQ(actual, expected) << "in " << name << ".ntl";
  // A clean case renders nothing with "error:" in it, and an empty .expected means clean.
  EXPECT_EQ(clean, actual.find(": error: ") == std::string::npos) << actual;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Diag, GoldenDiag, testing::ValuesIn(golden_names()), test_name);

}  // namespace
