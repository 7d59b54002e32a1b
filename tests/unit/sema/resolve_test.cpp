// declare + resolve: symbols, built-ins, kernel names, calls, suggestions.
#include <gtest/gtest.h>

#include "sema/kernels.hpp"
#include "sema_test_util.hpp"

namespace naut::test {

using ast::CallKind;
using ast::SymbolKind;

TEST(Resolve, NamesPointAtTheirSymbols) {
  auto a = analyze_text(case_2d("const k = 2\nfield c = 1\nstep {\n  c = c * k + t\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& rhs = std::get<ast::Binary>(a->rhs(0).node);
  const auto& mul = std::get<ast::Binary>(rhs.lhs->node);
  EXPECT_EQ(std::get<ast::NameRef>(mul.lhs->node).symbol, a->program.find("c"));
  EXPECT_EQ(std::get<ast::NameRef>(mul.rhs->node).symbol, a->program.find("k"));
  EXPECT_EQ(std::get<ast::NameRef>(rhs.rhs->node).symbol, a->program.find("t"));
  EXPECT_EQ(a->symbol("k").kind, SymbolKind::const_);
  EXPECT_TRUE(a->symbol("k").used);
  EXPECT_EQ(a->symbol("t").kind, SymbolKind::builtin);
}

TEST(Resolve, BuiltinsHaveTheirTypes) {
  auto a = analyze_text(case_3d("field c = 1\nstep {\n  c = c + id\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->symbol("r").type, Type::vector(3, Locality::per_particle));
  EXPECT_EQ(a->symbol("gid").type, Type::scalar(Locality::per_particle));
  EXPECT_EQ(a->symbol("t").type, Type::scalar(Locality::global));
  EXPECT_EQ(a->symbol("d_ij").type, Type::scalar(Locality::pair));
  ASSERT_TRUE(a->symbol("pi").value);
  EXPECT_DOUBLE_EQ(a->symbol("pi").value->scalar(), 3.141592653589793);
  ASSERT_TRUE(a->symbol("e_y").value);
  EXPECT_EQ(a->symbol("e_y").value->v[1], 1.0);
  EXPECT_EQ(a->symbol("e_y").value->v[0], 0.0);
}

TEST(Resolve, ImplicitDtIsAVarOfOneMillisecond) {
  auto a = analyze_text(case_2d("field c = 1\nstep {\n  c = c + dt\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& dt = a->symbol("dt");
  EXPECT_EQ(dt.kind, SymbolKind::var);
  EXPECT_TRUE(dt.implicit);
  EXPECT_EQ(dt.init, nullptr);
  ASSERT_TRUE(dt.value);
  EXPECT_DOUBLE_EQ(dt.value->scalar(), 0.001);
  EXPECT_EQ(dt.type, Type::scalar(Locality::global));
}

TEST(Resolve, DeclaredDtIsTheCasesVar) {
  auto a =
      analyze_text(case_2d("var dt = 5e-4\nfield c = 1\nstep {\n  c = c + dt\n  dt = dt * 2\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& dt = a->symbol("dt");
  EXPECT_FALSE(dt.implicit);
  EXPECT_TRUE(dt.written);
  ASSERT_TRUE(dt.value);
  EXPECT_DOUBLE_EQ(dt.value->scalar(), 5e-4);
  int count = 0;
  for (const auto& s : a->program.symbols) count += s.name == "dt";
  EXPECT_EQ(count, 1);
}

TEST(Resolve, KernelNamesAreConstantsHoldingTheirId) {
  auto a = analyze_text(case_2d(
      "field c = 1\nstep {\n  c = kernel(cubic, c, 0.1) + kernel_deriv(Wp52230, c, 0.1)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& cubic = a->symbol("cubic");
  EXPECT_EQ(cubic.kind, SymbolKind::kernel);
  ASSERT_TRUE(cubic.value);
  EXPECT_EQ(cubic.value->scalar(), sema::kernel_id({sema::KernelFamily::cubic, 2}));
  EXPECT_EQ(a->symbol("Wp52230").value->scalar(),
            sema::kernel_id({sema::KernelFamily::wendland_c2, 3}));
}

TEST(Resolve, CallsGetKindsAndCanonicalNames) {
  auto a = analyze_text(case_2d(
      "fn f(x) = 2 * x\nfield c = 1\nvar A = 0\nstep {\n  c = max(c, f(c))\n  A = max(c)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& m2 = std::get<ast::Call>(a->rhs(0).node);
  EXPECT_EQ(m2.kind, CallKind::builtin);
  EXPECT_EQ(m2.builtin, "max");
  const auto& f = std::get<ast::Call>(m2.args[1]->node);
  EXPECT_EQ(f.kind, CallKind::function);
  EXPECT_EQ(f.target, 0);
  const auto& m1 = std::get<ast::Call>(a->rhs(1).node);
  EXPECT_EQ(m1.kind, CallKind::reduction);
  EXPECT_EQ(m1.builtin, "max");
}

TEST(Resolve, UnknownNamesGetSuggestions) {
  auto a = analyze_text(case_2d("field density = 1\nstep {\n  density = densty * 2 + foo\n}\n"));
  EXPECT_FALSE(a->ok);
  ASSERT_EQ(a->errors().size(), 2u) << a->render();
  EXPECT_EQ(a->errors()[0], "unknown name 'densty'; did you mean 'density'?");
  EXPECT_EQ(a->errors()[1], "unknown name 'foo'");
}

TEST(Resolve, UnknownFunctionsSuggestBuiltins) {
  auto a = analyze_text(case_2d("field c = 1\nstep {\n  c = sqrtt(c)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "unknown function 'sqrtt'; did you mean 'sqrt'?");
}

TEST(Resolve, DuplicatesAreReportedOnceWithANote) {
  auto a = analyze_text(case_2d("const x = 1\nfield x = 2\nfield c = x\nstep {\n  c = c\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'x' is already declared");
  EXPECT_EQ(a->messages(Severity::note), std::vector<std::string>{"'x' was declared here"});
  EXPECT_EQ(a->symbol("x").kind, SymbolKind::const_);
}

TEST(Resolve, InitialValuesUseOnlyEarlierDeclarations) {
  auto a = analyze_text(case_2d("const a = b\nconst b = 1\nfield c = a\nstep {\n  c = c\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'b' is used before its declaration");
}

TEST(Resolve, EquationsMayUseLaterDeclarations) {
  auto a = analyze_text(case_2d("step {\n  c = c + k\n}\nfield c = 1\nconst k = 2\n"));
  EXPECT_TRUE(a->ok) << a->render();
}

TEST(Resolve, PairRefOfAGlobalIsAnError) {
  auto a =
      analyze_text(case_2d("param h = 1\nfield m = 1\npair p(m) : scalar within cell {\n"
                           "  sum m[j] * h[i] + h\n}\nstep {\n  m = p(m)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'h' is a param, not a per-particle value; write it without [i]");
}

TEST(Resolve, UnitVectorsStopAtTheDimension) {
  auto a = analyze_text(case_2d("field v : vector = e_x + e_y + e_z\nstep {\n  v = v\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'e_z' does not exist in a 2-D case");
}

}  // namespace naut::test
