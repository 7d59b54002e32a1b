// Syntax errors: the exact rendered diagnostics, one per mistake, and recovery.
#include <gtest/gtest.h>

#include "parse_helpers.hpp"

namespace naut::test {
namespace {

using namespace ast;

std::string errors_of(const std::string& text) {
  return parse(text, "e.ntl")->errors();
}

TEST(SyntaxErrors, ExpressionMissingAfterAssign) {
  EXPECT_EQ(errors_of("const x = = 2\n"),
            "e.ntl:1:11: error: expected an expression after '='\n"
            "  const x = = 2\n"
            "            ^\n");
  EXPECT_EQ(errors_of("const x =\n"),
            "e.ntl:1:10: error: expected an expression after '='\n"
            "  const x =\n"
            "           ^\n");
}

TEST(SyntaxErrors, ExpressionMissingAfterOperator) {
  EXPECT_EQ(errors_of("dimensions 3\nconst x = 1 +\n"),
            "e.ntl:2:14: error: expected an expression after '+'\n"
            "  const x = 1 +\n"
            "               ^\n");
  EXPECT_EQ(errors_of("step {\n  a = b *\n}\n"),
            "e.ntl:2:10: error: expected an expression after '*'\n"
            "    a = b *\n"
            "           ^\n");
}

TEST(SyntaxErrors, UnclosedParenthesis) {
  EXPECT_EQ(errors_of("const x = (1 + 2\nconst y = 3\n"),
            "e.ntl:1:17: error: expected ')' to close '(' opened at 1:11\n"
            "  const x = (1 + 2\n"
            "                  ^\n");
  EXPECT_EQ(errors_of("const x = [1, 2"),
            "e.ntl:1:16: error: expected ']' to close '[' opened at 1:11\n"
            "  const x = [1, 2\n"
            "                 ^\n");
}

TEST(SyntaxErrors, MissingCloserInsideArguments) {
  EXPECT_EQ(errors_of("const x = f(a b)\n"),
            "e.ntl:1:15: error: expected ')' to close '(' opened at 1:12\n"
            "  const x = f(a b)\n"
            "                ^\n");
}

TEST(SyntaxErrors, MismatchedAndUnmatchedClosers) {
  EXPECT_EQ(errors_of("const x = f(1]\n"),
            "e.ntl:1:14: error: expected ')' to close '(' opened at 1:12\n"
            "  const x = f(1]\n"
            "               ^\n");
  EXPECT_EQ(errors_of("const x = 1)\n"),
            "e.ntl:1:12: error: unexpected ')' without a matching '('\n"
            "  const x = 1)\n"
            "             ^\n");
}

TEST(SyntaxErrors, UnexpectedStartOfStatement) {
  EXPECT_EQ(errors_of("foo = 1\n"),
            "e.ntl:1:1: error: unexpected 'foo' at the start of a statement\n"
            "  foo = 1\n"
            "  ^~~\n");
  EXPECT_EQ(errors_of("}\n"),
            "e.ntl:1:1: error: unexpected '}' at the start of a statement\n"
            "  }\n"
            "  ^\n");
}

TEST(SyntaxErrors, UnexpectedStartOfEquation) {
  EXPECT_EQ(errors_of("step {\n  = 4\n}\n"),
            "e.ntl:2:3: error: unexpected '=' at the start of an equation\n"
            "    = 4\n"
            "    ^\n");
  EXPECT_EQ(errors_of("step { const x = 1 }\n"),
            "e.ntl:1:8: error: unexpected 'const' at the start of an equation\n"
            "  step { const x = 1 }\n"
            "         ^~~~~\n");
}

TEST(SyntaxErrors, UnterminatedString) {
  EXPECT_EQ(errors_of("particles p = file(\"abc\n"),
            "e.ntl:1:20: error: unterminated string\n"
            "  particles p = file(\"abc\n"
            "                     ^~~~\n");
}

TEST(SyntaxErrors, UnknownCharacter) {
  EXPECT_EQ(errors_of("const a = 3 $ 4\n"),
            "e.ntl:1:13: error: unknown character '$'\n"
            "  const a = 3 $ 4\n"
            "              ^\n");
  EXPECT_EQ(errors_of("field c = a && b\n"),
            "e.ntl:1:13: error: unknown character '&' (use 'and')\n"
            "  field c = a && b\n"
            "              ^\n");
  EXPECT_EQ(errors_of("const a = 1\x01\n"),
            "e.ntl:1:12: error: unknown character (byte 0x01)\n"
            "  const a = 1 \n"
            "             ^\n");
}

TEST(SyntaxErrors, MissingStatementEnd) {
  EXPECT_EQ(errors_of("const x = 1 2\n"),
            "e.ntl:1:13: error: expected a newline or ';' after the statement\n"
            "  const x = 1 2\n"
            "              ^\n");
  EXPECT_EQ(errors_of("step {\n  a = 1 b = 2\n}\n"),
            "e.ntl:2:9: error: expected a newline or ';' after the statement\n"
            "    a = 1 b = 2\n"
            "          ^\n");
}

TEST(SyntaxErrors, UnclosedBraceBeforeNextStatement) {
  EXPECT_EQ(errors_of("step {\n  a = 1\nrun until t >= 1\n"),
            "e.ntl:3:1: error: expected '}' to close '{' opened at 1:6\n"
            "  run until t >= 1\n"
            "  ^~~\n");
  EXPECT_EQ(errors_of("step {\n  a = 1\n"),
            "e.ntl:2:8: error: expected '}' to close '{' opened at 1:6\n"
            "    a = 1\n"
            "         ^\n");
}

TEST(SyntaxErrors, ExpectedKeywords) {
  EXPECT_EQ(errors_of("run forever\n"),
            "e.ntl:1:5: error: expected 'until' or 'for' after 'run'\n"
            "  run forever\n"
            "      ^~~~~~~\n");
  EXPECT_EQ(errors_of("field x vector = 0\n"),
            "e.ntl:1:9: error: expected '=' after 'x'\n"
            "  field x vector = 0\n"
            "          ^~~~~~\n");
  EXPECT_EQ(errors_of("var a = 1, b\n"),
            "e.ntl:1:13: error: expected '=' after 'b'\n"
            "  var a = 1, b\n"
            "              ^\n");
}

TEST(SyntaxErrors, PairNeedsWithin) {
  EXPECT_EQ(errors_of("pair p(a) cell {\n  sum a[j]\n}\n"),
            "e.ntl:1:11: error: expected 'within' after ')'\n"
            "  pair p(a) cell {\n"
            "            ^~~~\n");
  EXPECT_EQ(errors_of("pair p(a) : within cell {\n  sum a[j]\n}\n"),
            "e.ntl:1:13: error: expected a name after ':'\n"
            "  pair p(a) : within cell {\n"
            "              ^~~~~~\n");
}

TEST(SyntaxErrors, Subscripts) {
  EXPECT_EQ(errors_of("pair p(a) : vector within cell {\n  sum a[k]\n}\n"),
            "e.ntl:2:9: error: expected 'i' or 'j' in the subscript of 'a'\n"
            "    sum a[k]\n"
            "          ^\n");
  EXPECT_EQ(errors_of("const x = [1, 2] [3]\n"),
            "e.ntl:1:18: error: a subscript [i] or [j] can only follow a name\n"
            "  const x = [1, 2] [3]\n"
            "                   ^\n");
}

TEST(SyntaxErrors, PairBody) {
  EXPECT_EQ(errors_of("pair p(a) : scalar within cell {\n  let x = a[i]\n  x = 3\n}\n"),
            "e.ntl:3:3: error: unexpected 'x' in a pair body (expected 'let' or 'sum')\n"
            "    x = 3\n"
            "    ^\n");
  EXPECT_EQ(errors_of("pair p(a) : scalar within cell {\n  let x = a[i]\n}\n"),
            "e.ntl:3:1: error: a pair body needs a 'sum' line before '}'\n"
            "  }\n"
            "  ^\n");
  EXPECT_EQ(errors_of("pair p(a) : scalar within cell {\n  sum a[j]\n  sum a[i]\n}\n"),
            "e.ntl:3:3: error: a pair body has only one 'sum'\n"
            "    sum a[i]\n"
            "    ^~~\n");
}

TEST(SyntaxErrors, FixedWords) {
  EXPECT_EQ(errors_of("dimensions 4\n"),
            "e.ntl:1:12: error: dimensions must be 1, 2 or 3\n"
            "  dimensions 4\n"
            "             ^\n");
  EXPECT_EQ(errors_of("field v : vec = 0\n"),
            "e.ntl:1:11: error: unknown shape 'vec' (expected scalar, vector or matrix)\n"
            "  field v : vec = 0\n"
            "            ^~~\n");
  EXPECT_EQ(errors_of("output every 1 as vtkk\n"),
            "e.ntl:1:19: error: unknown output format 'vtkk' (expected vtk, vtk_binary, hdf5 or "
            "none)\n"
            "  output every 1 as vtkk\n"
            "                    ^~~~\n");
  EXPECT_EQ(errors_of("domain {\n  cel = 1\n}\n"),
            "e.ntl:2:3: error: unknown domain setting 'cel' (expected cell, min, max or boundary)\n"
            "    cel = 1\n"
            "    ^~~\n");
  EXPECT_EQ(errors_of("particles p = grid(size = 1)\n"),
            "e.ntl:1:15: error: unknown particle source 'grid' (expected lattice, file or "
            "snapshot)\n"
            "  particles p = grid(size = 1)\n"
            "                ^~~~\n");
  EXPECT_EQ(errors_of("run until time >= 1\n"),
            "e.ntl:1:11: error: expected 't >= …' after 'until'\n"
            "  run until time >= 1\n"
            "            ^~~~\n");
  EXPECT_EQ(errors_of("field n = r antisymetric\n"),
            "e.ntl:1:13: error: unexpected 'antisymetric' after the field's value (expected "
            "'antisymmetric' or the end of the statement)\n"
            "  field n = r antisymetric\n"
            "              ^~~~~~~~~~~~\n");
}

TEST(SyntaxErrors, LexicalErrors) {
  EXPECT_EQ(errors_of("const a = 1 /* never closed\nconst b = 2\n"),
            "e.ntl:1:13: error: unterminated comment\n"
            "  const a = 1 /* never closed\n"
            "              ^~\n");
  EXPECT_EQ(errors_of("const a = 1e+\n"),
            "e.ntl:1:11: error: malformed number '1e+': the exponent needs digits\n"
            "  const a = 1e+\n"
            "            ^~~\n");
  EXPECT_EQ(errors_of("const a = 1e999\n"),
            "e.ntl:1:11: error: number '1e999' is out of range\n"
            "  const a = 1e999\n"
            "            ^~~~~\n");
  EXPECT_EQ(errors_of("particles p = file(\"a\\tb\")\n"),
            "e.ntl:1:22: error: unknown escape '\\t' in a string (only \\\" and \\\\)\n"
            "  particles p = file(\"a\\tb\")\n"
            "                       ^~\n");
}

TEST(SyntaxErrors, Calls) {
  EXPECT_EQ(errors_of("const x = (a+b)(c)\n"),
            "e.ntl:1:16: error: only a function name (NAME or MODULE.NAME) can be called\n"
            "  const x = (a+b)(c)\n"
            "                 ^\n");
  EXPECT_EQ(errors_of("field f = sum + 1\n"),
            "e.ntl:1:11: error: expected '(' after 'sum'\n"
            "  field f = sum + 1\n"
            "            ^~~\n");
  EXPECT_EQ(errors_of("const x = f(a,)\n"),
            "e.ntl:1:15: error: expected an expression after ','\n"
            "  const x = f(a,)\n"
            "                ^\n");
  EXPECT_EQ(errors_of("const x = v.\n"),
            "e.ntl:1:13: error: expected a name after '.'\n"
            "  const x = v.\n"
            "              ^\n");
}

TEST(SyntaxErrors, TruncatedStatements) {
  EXPECT_EQ(errors_of("const x"),
            "e.ntl:1:8: error: expected '=' after 'x'\n"
            "  const x\n"
            "         ^\n");
  EXPECT_EQ(errors_of("particles p = lattice(origin = 1"),
            "e.ntl:1:33: error: expected ')' to close '(' opened at 1:22\n"
            "  particles p = lattice(origin = 1\n"
            "                                  ^\n");
}

// Several mistakes: each reported once, in order; the good statements still parse.
TEST(SyntaxErrors, RecoversAtStatementBoundaries) {
  auto p = parse(
      "dimensions 2\n"
      "const a = (1 +\n"
      "const b = 2\n"
      "step {\n"
      "  x = 1 +\n"
      "  y = f(\n"
      "  z = 3\n"
      "}\n"
      "fild q = 1\n"
      "run until t >= 1\n",
      "e.ntl");
  EXPECT_EQ(p->errors(),
            "e.ntl:2:15: error: expected ')' to close '(' opened at 2:11\n"
            "  const a = (1 +\n"
            "                ^\n"
            "e.ntl:5:10: error: expected an expression after '+'\n"
            "    x = 1 +\n"
            "           ^\n"
            "e.ntl:7:8: error: expected ')' to close '(' opened at 6:8\n"
            "    z = 3\n"
            "         ^\n"
            "e.ntl:9:1: error: unexpected 'fild' at the start of a statement\n"
            "  fild q = 1\n"
            "  ^~~~\n");
  // `y = f(` runs on into the next line (a newline inside brackets continues a statement), so
  // `z = 3` belongs to it: the step keeps no equation. `const a` is dropped, the rest parses.
  ASSERT_EQ(p->module.items.size(), 4u);
  EXPECT_TRUE(item<StepDecl>(*p, 2).equations.empty());
  EXPECT_EQ(item<Dimensions>(*p, 0).value, 2);
  EXPECT_EQ(item<GlobalDecl>(*p, 1).items[0].name.name, "b");
  EXPECT_TRUE(std::holds_alternative<RunDecl>(p->module.items[3].node));
}

TEST(SyntaxErrors, OneDiagnosticPerBrokenEquation) {
  auto p = parse("step {\n  a = f(b c)\n  b = 2 3\n  c = (1\n  d = 4\n}\n", "e.ntl");
  EXPECT_EQ(p->diags.error_count(), 3) << p->errors();
  const auto& all = p->diags.all();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].range.line, 2u);
  EXPECT_EQ(all[1].range.line, 3u);
  EXPECT_EQ(all[2].message, "expected ')' to close '(' opened at 4:7");
}

// An expression broken over two lines without brackets: one diagnostic, not two.
TEST(SyntaxErrors, LineContinuationWithoutBrackets) {
  EXPECT_EQ(errors_of("const x = 1 +\n  2\nstep {\n  a = b *\n    c\n}\n"),
            "e.ntl:1:14: error: expected an expression after '+'\n"
            "  const x = 1 +\n"
            "               ^\n"
            "e.ntl:4:10: error: expected an expression after '*'\n"
            "    a = b *\n"
            "           ^\n");
}

TEST(SyntaxErrors, EmptyStatementsAreFine) {
  auto p = parse(";;\nconst x = 1;;\n;\nstep { ; a = 1;; b = 2; }\n");
  EXPECT_EQ(p->errors(), "");
  EXPECT_EQ(p->module.items.size(), 2u);
}

TEST(SyntaxErrors, ErrorLimitStopsReporting) {
  std::string text;
  for (int k = 0; k < 500; ++k) text += "$\n";
  auto p = parse(text, "e.ntl");
  EXPECT_EQ(p->diags.error_count(), 100);
  EXPECT_EQ(p->diags.all().back().message, "too many errors; stopping here");
}

}  // namespace
}  // namespace naut::test
