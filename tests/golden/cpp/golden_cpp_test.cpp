// Golden tests of the generated C++ (see CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/codegen.hpp"
#include "driver/frontend.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path source = NAUT_SOURCE_DIR;
const fs::path here = source / "tests" / "golden" / "cpp";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool updating() {
  const char* u = std::getenv("NAUT_UPDATE_GOLDEN");
  return u && std::string(u) == "1";
}

/// The C++ nautc generates for a case, with machine-independent options.
std::string generate(const fs::path& ntl, std::string& errors) {
  naut::driver::FrontEndOptions fo;
  fo.lib_dir = (source / "lib").string();
  naut::driver::FrontEnd fe;
  if (!naut::driver::run_front_end(ntl.string(), fo, fe)) {
    errors = fe.diags->render();
    return "";
  }
  naut::CodegenOptions co;
  co.case_name = ntl.stem().string();
  co.source_name = ntl.filename().string();
  co.source_dir = ".";  // the real driver embeds the case's absolute directory
  return naut::generate_cpp(fe.loops, fe.sources, co);
}

/// Line number and both lines of the first difference ("" when equal).
std::string first_difference(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ea = !std::getline(a, la), eb = !std::getline(b, lb);
    if (ea && eb) return "";
    if (ea != eb || la != lb)
      return "line " + std::to_string(line) + ":\n  expected: " + (ea ? "<end>" : la) +
             "\n  actual:   " + (eb ? "<end>" : lb);
  }
}

void check(const fs::path& ntl, const fs::path& expected) {
  SCOPED_TRACE(ntl.string());
  std::string errors;
  const std::string got = generate(ntl, errors);
  ASSERT_TRUE(errors.empty()) << errors;
  ASSERT_FALSE(got.empty());
  if (updating()) {
    fs::create_directories(expected.parent_path());
    std::ofstream(expected, std::ios::binary) << got;
    return;
  }
  ASSERT_TRUE(fs::exists(expected)) << "no " << expected << " (run with NAUT_UPDATE_GOLDEN=1)";
  const std::string diff = first_difference(slurp(expected), got);
  EXPECT_TRUE(diff.empty()) << expected.string() << " differs at " << diff
                            << "\n(NAUT_UPDATE_GOLDEN=1 regenerates; then read the diff)";
}

std::vector<fs::path> ntl_files(const fs::path& dir) {
  std::vector<fs::path> v;
  if (!fs::is_directory(dir)) return v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".ntl") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(GoldenCpp, TestCases) {
  const auto files = ntl_files(here / "cases");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) check(f, here / "expected" / (f.stem().string() + ".cpp.expected"));
}

TEST(GoldenCpp, EveryExample) {
  const fs::path examples = source / "examples";
  const auto files = ntl_files(examples);
  for (const auto& f : files) {
    fs::path rel = fs::relative(f, examples);
    rel.replace_extension(".cpp.expected");
    check(f, here / "expected" / "examples" / rel);
  }
  if (files.empty()) GTEST_SKIP() << "no examples yet";
}

/// Generation is deterministic: the same case twice gives the same text.
TEST(GoldenCpp, Deterministic) {
  const auto files = ntl_files(here / "cases");
  ASSERT_FALSE(files.empty());
  std::string e1, e2;
  EXPECT_EQ(generate(files[0], e1), generate(files[0], e2));
}

}  // namespace
