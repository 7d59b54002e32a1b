// Robustness: no crash, hang or stack overflow on any input; a diagnostic where one is due.
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <random>

#include "parse_helpers.hpp"

namespace naut::test {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Every diagnostic points into the file (or nowhere) and renders.
void expect_sane(const Parsed& p) {
  const SourceFile& f = p.sources.file(p.file);
  for (const Diagnostic& d : p.diags.all()) {
    if (!d.range.valid()) continue;
    EXPECT_EQ(d.range.file, p.file);
    EXPECT_LE(d.range.line, f.line_starts.size());
    EXPECT_GE(d.range.col, 1u);
    EXPECT_FALSE(d.message.empty());
  }
  EXPECT_EQ(p.diags.render().empty(), p.diags.all().empty());
}

std::vector<std::string> sample_cases() {
  std::vector<std::string> out{doc_case()};
  for (const char* dir : {"examples", "lib"}) {
    std::filesystem::path root = std::filesystem::path(NAUT_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (auto& e : std::filesystem::recursive_directory_iterator(root))
      if (e.path().extension() == ".ntl" && out.size() < 4) out.push_back(read_file(e.path()));
  }
  return out;
}

TEST(Robust, EveryPrefixOfACase) {
  bool first = true;  // every prefix of the document's case, 300 of each other case
  for (const std::string& text : sample_cases()) {
    std::size_t step = first ? 1 : std::max<std::size_t>(1, text.size() / 300);
    first = false;
    for (std::size_t n = 0; n <= text.size(); n += step) {
      auto p = parse(text.substr(0, n));
      expect_sane(*p);
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_EQ(parse(doc_case())->errors(), "");
}

TEST(Robust, BinaryGarbage) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 200; ++round) {
    std::string text(1 + rng() % 3000, '\0');
    for (char& c : text) c = static_cast<char>(rng() % 256);
    auto p = parse(text);
    EXPECT_TRUE(p->diags.has_errors());
    expect_sane(*p);
  }
}

TEST(Robust, TokenSoup) {
  const char* pieces[] = {
      "const", "x",      "=",    "1",     "(",      ")",      "[",     "]",     "{",   "}",  "\n",
      ";",     "step",   "pair", ":",     "vector", "within", "cell",  "sum",   "let", "-",  "+",
      "^",     "not",    "?",    ",",     ".",      "i",      "j",     "\"s\"", "\"",  "/*", "*/",
      "//",    "domain", "run",  "until", "t",      ">=",     "field", "plus",  " "};
  std::mt19937 rng(7);
  for (int round = 0; round < 300; ++round) {
    std::string text;
    int n = 1 + static_cast<int>(rng() % 200);
    for (int k = 0; k < n; ++k) text += std::string(pieces[rng() % std::size(pieces)]) + " ";
    auto p = parse(text);
    expect_sane(*p);
  }
}

TEST(Robust, TenMegabytes) {
  std::string text = "dimensions 2\n";
  int lines = 0;
  while (text.size() < 10'000'000) {
    text += "const c" + std::to_string(lines) + " = " + std::to_string(lines) + ".5 * 2 + c" +
            std::to_string(lines > 0 ? lines - 1 : 0) + " / 3  // comment\n";
    ++lines;
  }
  double t0 = cpu_seconds();
  auto p = parse(text);
  double used = cpu_seconds() - t0;
  EXPECT_EQ(p->errors(), "");
  EXPECT_EQ(p->module.items.size(), static_cast<std::size_t>(lines) + 1);
  // A guard against quadratic behaviour, not a benchmark: 3.5 s in a release build here; the
  // sanitizer build is about 10 times slower (36 s measured in CI).
#if defined(__SANITIZE_ADDRESS__)
  const double limit = 150.0;
#else
  const double limit = 30.0;
#endif
  EXPECT_LT(used, limit) << "CPU seconds to parse 10 MB";
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int k = 0; k < n; ++k) out += s;
  return out;
}

TEST(Robust, DeepParentheses) {
  std::string text =
      "const x = " + repeat("(", 10000) + "1" + repeat(")", 10000) + "\nconst y = 2\n";
  auto p = parse(text, "e.ntl");
  ASSERT_EQ(p->diags.all().size(), 1u) << p->errors();
  EXPECT_EQ(p->diags.all()[0].message, "expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(p->diags.all()[0].range.col, 11u + 256u);
  ASSERT_EQ(p->module.items.size(), 1u);  // the next statement still parses
  expect_sane(*p);
}

TEST(Robust, DeepNegations) {
  auto p = parse("const x = " + repeat("-(", 10000) + "1" + repeat(")", 10000) + "\n");
  ASSERT_EQ(p->diags.error_count(), 1) << p->errors();
  EXPECT_EQ(p->diags.all()[0].message, "expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(parse("const x = " + repeat("- ", 100000) + "1\n")->diags.error_count(), 1);
  EXPECT_EQ(parse("const x = " + repeat("not ", 100000) + "1\n")->diags.error_count(), 1);
}

TEST(Robust, DeepRightAssociativeChains) {
  EXPECT_EQ(parse("const x = " + repeat("a ^ ", 10000) + "1\n")->diags.all().at(0).message,
            "expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(parse("const x = " + repeat("a ? b : ", 10000) + "1\n")->diags.all().at(0).message,
            "expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(parse("const x = " + repeat("[", 10000) + "\n")->diags.all().at(0).message,
            "expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(parse(repeat("{", 100000))->diags.all().at(0).message,
            "expression nested too deeply (more than 256 levels)");
}

TEST(Robust, LongChains) {
  auto p = parse("const x = 1" + repeat(" + 1", 100000) + "\nconst y = 1\n");
  ASSERT_EQ(p->diags.error_count(), 1) << p->errors();
  EXPECT_EQ(p->diags.all()[0].message, "expression too long (more than 4000 operators)");
  EXPECT_EQ(p->module.items.size(), 1u);
  EXPECT_EQ(parse("const x = a" + repeat(".b", 100000) + "\n")->diags.all().at(0).message,
            "expression too long (more than 4000 operators)");
}

TEST(Robust, LimitsAreAccepted) {
  // Just under the limits parses, with the AST as deep as written.
  auto p = parse("const x = " + repeat("(", 250) + "1" + repeat(")", 250) + "\n");
  EXPECT_EQ(p->errors(), "");
  auto q = parse("const x = 1" + repeat(" * 2", 3999) + "\n");
  EXPECT_EQ(q->errors(), "");
  const ast::Expr* e = std::get<ast::GlobalDecl>(q->module.items.at(0).node).items[0].value.get();
  int depth = 0;
  while (auto* b = std::get_if<ast::Binary>(&e->node)) {
    e = b->lhs.get();
    ++depth;
  }
  EXPECT_EQ(depth, 3999);
  ParseOptions tight;
  tight.max_depth = 3;
  EXPECT_TRUE(parse("const x = ((((1))))\n", "t.ntl", tight)->diags.has_errors());
  EXPECT_FALSE(parse("const x = (((1)))\n", "t.ntl", tight)->diags.has_errors());
}

TEST(Robust, HugeTokensAndLines) {
  auto p = parse("const " + std::string(1'000'000, 'a') + " = 1\n");
  EXPECT_EQ(p->errors(), "");
  auto q = parse("const x = [" + repeat("1, ", 200000) + "1]\n");
  EXPECT_EQ(q->errors(), "");
  auto r = parse(std::string(100000, '\n') + "const x = (" + std::string(100000, '\n'));
  EXPECT_EQ(r->diags.error_count(), 1);
}

}  // namespace
}  // namespace naut::test
