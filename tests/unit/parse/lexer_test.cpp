// The hand-written lexer agrees with the ANTLR lexer generated from Ntl.g4, token for token.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "parse/state.hpp"
#include "parse_helpers.hpp"

namespace naut::test {
namespace {

using parse_detail::ParseState;
using parse_detail::Tok;

std::string show(const Tok& t) {
  return std::to_string(t.type) + "@" + std::to_string(t.start) + "-" + std::to_string(t.stop) +
         " " + std::to_string(t.line) + ":" + std::to_string(t.col) + "-" +
         std::to_string(t.end_line) + ":" + std::to_string(t.end_col) + (t.hidden ? " h" : "");
}

void expect_same_tokens(const std::string& text) {
  ParseState fast, ref;
  fast.text = ref.text = text;
  parse_detail::lex(fast);
  parse_detail::lex_reference(ref);
  ASSERT_EQ(fast.toks.size(), ref.toks.size()) << "input: " << text;
  for (std::size_t k = 0; k < ref.toks.size(); ++k)
    ASSERT_EQ(show(fast.toks[k]), show(ref.toks[k])) << "token " << k << " of: " << text;
}

TEST(Lexer, AgreesOnTheDocumentCase) {
  expect_same_tokens(doc_case());
}

TEST(Lexer, AgreesOnTrickyPieces) {
  for (const char* s : {"",
                        "a",
                        "1",
                        "1.",
                        ".5",
                        "1.5e3",
                        "1e",
                        "1e+",
                        "1E-x",
                        "1.e5",
                        "..5",
                        "1..2",
                        "3e_x",
                        "\"abc\"",
                        "\"abc",
                        "\"a\\\"b\"",
                        "\"a\\\\\"",
                        "\"ab\\\"",
                        "\"ab\\",
                        "\"a\\\nb\"",
                        "//",
                        "// c\r\n",
                        "/**/",
                        "/*/",
                        "/* a */ b",
                        "/* open",
                        "a/b",
                        "a//b",
                        "\r",
                        "\r\r\n",
                        "  \r\n",
                        "\t\f x",
                        "<=>=!=!==<>",
                        "!",
                        "&&",
                        "|",
                        "é",
                        "\xff\xfe",

                        "steps step stepss _a A9 9A",
                        "i j all self sum(x)",
                        "{[(;)]}",
                        "a.b.c",
                        "x ? y : z"})
    expect_same_tokens(s);
  expect_same_tokens(std::string("nul\0byte\0", 9));
  expect_same_tokens(std::string("a\0b", 3));
}

TEST(Lexer, AgreesOnRandomInput) {
  const char* pieces[] = {"a",        "Z_9",   "12", "3.", ".4", "5e",    "6e-", "7E+8", "\"",
                          "\\",       "\"s\"", "/",  "*",  "//", "/*",    "*/",  "\n",   "\r",
                          "\r\n",     " ",     "\t", "=",  "<",  ">",     "!",   ".",    "$",
                          "\xc3\xa9", "{",     "}",  "(",  ")",  "const", "sum"};
  std::mt19937 rng(99);
  for (int round = 0; round < 400; ++round) {
    std::string text;
    int n = static_cast<int>(rng() % 60);
    for (int k = 0; k < n; ++k) text += pieces[rng() % std::size(pieces)];
    expect_same_tokens(text);
    if (::testing::Test::HasFatalFailure()) return;
  }
  for (int round = 0; round < 100; ++round) {
    std::string text(rng() % 500, '\0');
    for (char& c : text) c = static_cast<char>(rng() % 256);
    expect_same_tokens(text);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(Lexer, AgreesOnTheSourceTree) {
  int files = 0;
  for (const char* dir : {"examples", "lib", "tests"}) {
    std::filesystem::path root = std::filesystem::path(NAUT_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (auto& e : std::filesystem::recursive_directory_iterator(root))
      if (e.path().extension() == ".ntl") {
        expect_same_tokens(read_file(e.path()));
        ++files;
      }
  }
  SUCCEED() << files << " files";
}

}  // namespace
}  // namespace naut::test
