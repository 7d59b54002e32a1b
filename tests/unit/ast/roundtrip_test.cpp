// print → parse → print is stable, and printing never changes what a file means: on inline
// snippets and on every .ntl of the source tree.
#include <gtest/gtest.h>

#include <filesystem>

#include "../parse/parse_helpers.hpp"

namespace naut::test {
namespace {

// Parses `text`, prints it, parses the print: the second print equals the first and both
// parses have the same structure. Returns the first print.
std::string check_round_trip(const std::string& text, const std::string& name) {
  auto first = parse(text, name);
  EXPECT_EQ(first->errors(), "") << name << " does not parse cleanly";
  std::string printed = print_module(first->module);
  auto second = parse(printed, name);
  EXPECT_EQ(second->errors(), "") << name << ": the printed text does not parse:\n" << printed;
  EXPECT_EQ(print_module(second->module), printed) << name << ": print is not stable";
  EXPECT_EQ(dump(second->module), dump(first->module)) << name << ": printing changed the AST";
  return printed;
}

TEST(RoundTrip, Snippets) {
  const char* snippets[] = {
      doc_case(),
      "dimensions 1\nseed 7\nconst a = 1, b = -2e-3\nparam p = a ? b : 1\n",
      "field x : matrix = [[1, 0], [0, 1]] antisymmetric\nfield y = -x.y ^ 2\n",
      "particles a = file(\"p \\\"q\\\".xyz\") gid = 3\nparticles b = snapshot(\"s.vtk\")\n",
      "fn f(a, b) = (a + b) * (a - b)\nfn g() = not (true and false) or 1 < 2\n",
      "pair p(X, R) : scalar within R[i] + R[j] including self {\n  let d = d_ij\n  let e = 2\n"
      "  sum X[j] * d\n} plus X\npair q() : vector within all { sum n_ij }\n",
      "step {\n  // c\n  n: a = (b ? c : d) + 1 where gid != 0; b = - -b\n}\n",
      "run for 10 steps\noutput every dt * (1 + 2) as hdf5 fields a, b, c\n",
      "const a = 2 ^ -3 ^ 2\nconst b = (-2) ^ 2\nconst c = -(a * b)\nconst d = (a - b) - (c - d)\n",
      "domain { cell = [0.1, 0.2]  min = [0, 0]  max = [1, 1]  boundary = [periodic, cutoff] }\n",
  };
  int k = 0;
  for (const char* s : snippets) check_round_trip(s, "snippet" + std::to_string(k++) + ".ntl");
}

TEST(RoundTrip, CommentsAreKept) {
  std::string printed = check_round_trip(
      "// top\n\n// more\ndimensions 2\n// a\nconst a = 1\nstep {\n  // inner\n  a = 2\n}\n",
      "c.ntl");
  EXPECT_EQ(
      printed,
      "// top\n// more\ndimensions 2\n\n// a\nconst a = 1\n\nstep {\n  // inner\n  a = 2\n}\n");
}

// Files under examples/, lib/, tests/ (deliberately broken tests/golden/diag/syntax_*.ntl aside)
// must be syntactically valid and round-trip.
TEST(RoundTrip, SourceTreeFiles) {
  int files = 0;
  for (const char* dir : {"examples", "lib", "tests"}) {
    std::filesystem::path root = std::filesystem::path(NAUT_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (auto& e : std::filesystem::recursive_directory_iterator(root)) {
      const std::filesystem::path& path = e.path();
      if (path.extension() != ".ntl") continue;
      bool broken_on_purpose = path.parent_path().filename() == "diag" &&
                               path.parent_path().parent_path().filename() == "golden" &&
                               path.filename().string().rfind("syntax_", 0) == 0;
      if (broken_on_purpose) continue;
      std::string rel = std::filesystem::relative(path, NAUT_SOURCE_DIR).string();
      check_round_trip(read_file(path), rel);
      ++files;
    }
  }
  std::cout << "[ round trip ] " << files << " files\n";
}

}  // namespace
}  // namespace naut::test
