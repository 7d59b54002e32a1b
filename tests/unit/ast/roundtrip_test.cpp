// print → parse → print is stable, and printing never changes what a file means: on inline
// snippets and on every .ntl of the source tree.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "../parse/parse_helpers.hpp"

namespace naut::test {
namespace {

/// The module without its attached comments (the printer may move a comment from inside a
/// statement to before it, which changes what the parser attaches; the comments themselves are
/// compared by all_comments()).
ast::Module without_comments(ast::Module m) {
  for (ast::Item& it : m.items) {
    it.comments.clear();
    if (auto* s = std::get_if<ast::StepDecl>(&it.node))
      for (ast::Equation& e : s->equations) e.comments.clear();
  }
  return m;
}

/// Every comment's text (trailing blanks of a line comment dropped), sorted.
std::vector<std::string> all_comments(const ast::Module& m) {
  std::vector<std::string> out;
  for (const ast::Comment& c : m.comments) {
    std::string t = c.text;
    if (t.rfind("//", 0) == 0)
      while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.pop_back();
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Parses `text`, prints it, parses the print: the second print equals the first, both parses
// have the same structure and every comment survives. Returns the first print.
std::string check_round_trip(const std::string& text, const std::string& name) {
  auto first = parse(text, name);
  EXPECT_EQ(first->errors(), "") << name << " does not parse cleanly";
  std::string printed = print_module(first->module);
  auto second = parse(printed, name);
  EXPECT_EQ(second->errors(), "") << name << ": the printed text does not parse:\n" << printed;
  EXPECT_EQ(print_module(second->module), printed) << name << ": print is not stable";
  EXPECT_EQ(dump(without_comments(std::move(second->module))),
            dump(without_comments(std::move(first->module))))
      << name << ": printing changed the AST";
  EXPECT_EQ(all_comments(second->module), all_comments(first->module))
      << name << ": a comment was lost or changed:\n"
      << printed;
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

TEST(RoundTrip, EveryKindOfCommentIsKept) {
  const std::string text =
      "/* file header\n   over two lines */\n"
      "dimensions 2  // two\n"
      "const a = 1 /* one */, b = 2  // after b\n"
      "field f = [a,  // inside a bracket\n"
      "  // own line inside the bracket\n"
      "  b]\n"
      "domain {  // the box\n"
      "  cell = 1  // cell\n"
      "  /* before min */ min = [0, 0]\n"
      "  max = [1, 1]\n"
      "  boundary = periodic\n"
      "  // before the brace\n"
      "}  // after the brace\n"
      "pair p(X) : scalar within cell {  // head\n"
      "  // about d\n"
      "  let d = d_ij  // let\n"
      "  sum X[j] * d  // sum\n"
      "  // last in the body\n"
      "} plus X  // plus\n"
      "step {\n"
      "  f = f + p(a)  // eq\n"
      "  /* block */ // and line\n"
      "  f = f /* over\n  two lines */ // after it\n"
      "}\n"
      "// at the end\n";
  const std::string printed = check_round_trip(text, "kinds.ntl");
  EXPECT_EQ(printed,
            "/* file header\n   over two lines */\n"
            "dimensions 2  // two\n"
            "\n"
            "const a = 1, b = 2  /* one */  // after b\n"
            "\n"
            "// own line inside the bracket\n"
            "field f = [a, b]  // inside a bracket\n"
            "\n"
            "domain {  // the box\n"
            "  cell = 1  // cell\n"
            "  /* before min */\n"
            "  min = [0, 0]\n"
            "  max = [1, 1]\n"
            "  boundary = periodic\n"
            "  // before the brace\n"
            "}  // after the brace\n"
            "\n"
            "pair p(X) : scalar within cell {  // head\n"
            "  // about d\n"
            "  let d = d_ij  // let\n"
            "  sum X[j] * d  // sum\n"
            "  // last in the body\n"
            "} plus X  // plus\n"
            "\n"
            "step {\n"
            "  f = f + p(a)  // eq\n"
            "\n"
            "  /* block */\n"
            "  // and line\n"
            "  f = f  /* over\n  two lines */  // after it\n"
            "}\n"
            "\n"
            "// at the end\n");
}

// Files under examples/, lib/, tests/ (deliberately broken tests/golden/diag/syntax_*.ntl and the
// fuzzer's inputs under tests/fuzz/ aside)
// must be syntactically valid and round-trip.
TEST(RoundTrip, SourceTreeFiles) {
  int files = 0;
  for (const char* dir : {"examples", "lib", "tests"}) {
    std::filesystem::path root = std::filesystem::path(NAUT_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (auto& e : std::filesystem::recursive_directory_iterator(root)) {
      const std::filesystem::path& path = e.path();
      if (path.extension() != ".ntl") continue;
      const std::string rel_path = std::filesystem::relative(path, NAUT_SOURCE_DIR).string();
      bool broken_on_purpose = (path.parent_path().filename() == "diag" &&
                                path.parent_path().parent_path().filename() == "golden" &&
                                path.filename().string().rfind("syntax_", 0) == 0) ||
                               rel_path.rfind("tests/fuzz/", 0) == 0;  // fuzzer inputs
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
