// instantiate: fn expansions and pair instances.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

using ast::CallKind;

TEST(Instantiate, FnCallsExpandWithTheirArguments) {
  auto a =
      analyze_text(case_2d("fn sq(x) = x * x\nfn norm2(v) = sq(v.x) + sq(v.y)\nfield s = 1\n"
                           "step {\n  s = norm2(r + [s, 1])\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& call = std::get<ast::Call>(a->rhs(0).node);
  EXPECT_EQ(call.kind, CallKind::function);
  ASSERT_TRUE(call.expansion);
  EXPECT_EQ(show(*call.expansion),
            "(sq((r + [s, 1]).x){((r + [s, 1]).x * (r + [s, 1]).x)} + "
            "sq((r + [s, 1]).y){((r + [s, 1]).y * (r + [s, 1]).y)})");
  EXPECT_EQ(call.expansion->type, Type::scalar(Locality::per_particle));
  EXPECT_EQ(a->rhs(0).type, call.expansion->type);
}

TEST(Instantiate, RecursionIsAnError) {
  auto a = analyze_text(case_2d("fn f(x) = x + f(x)\nfield s = 1\nstep {\n  s = f(s) + f(2)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'f' calls itself; functions cannot be recursive");
}

TEST(Instantiate, PairParametersBecomeSidesOfTheirArguments) {
  auto a = analyze_text(case_2d(
      "const k = 3\nvar A = 1\nfield m = 1\nfield rho = 0\n"
      "pair p(x, c) : scalar within cell including self {\n"
      "  let w = kernel(cubic, d_ij, 0.1)\n  sum (x[j] - x[i]) * c * w + r[j].x\n} plus c * x\n"
      "step {\n  rho = p(2 * m + r.x + k, A)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  ASSERT_EQ(a->program.pair_instances.size(), 1u);
  const auto& call = std::get<ast::Call>(a->rhs(0).node);
  EXPECT_EQ(call.kind, CallKind::pair);
  EXPECT_EQ(call.instance, 0);
  const auto& inst = a->program.pair_instances[0];
  EXPECT_EQ(inst.pair, 0);
  EXPECT_EQ(inst.call, &call);
  EXPECT_TRUE(inst.including_self);
  EXPECT_EQ(inst.within_kind, ast::WithinKind::cell);
  ASSERT_EQ(inst.lets.size(), 1u);
  const auto& w = a->program.symbols[static_cast<std::size_t>(inst.lets[0].symbol)];
  EXPECT_EQ(w.kind, ast::SymbolKind::let);
  EXPECT_EQ(w.name, "w");
  EXPECT_EQ(w.type, Type::scalar(Locality::pair));
  EXPECT_EQ(show(*inst.lets[0].value), "kernel(cubic, d_ij, 0.1)");
  EXPECT_EQ(show(*inst.sum),
            "(((((((2 * m[j]) + r[j].x) + k) - (((2 * m[i]) + r[i].x) + k)) * A) * w) + r[j].x)");
  EXPECT_EQ(show(*inst.plus), "(A * (((2 * m) + r.x) + k))");
  EXPECT_EQ(inst.result, Type::scalar(Locality::per_particle));
  EXPECT_EQ(inst.sum->type, Type::scalar(Locality::pair));
  EXPECT_EQ(inst.plus->type, Type::scalar(Locality::per_particle));
  EXPECT_EQ(a->rhs(0).type, Type::scalar(Locality::per_particle));
  // The let reference in the sum points at the let's symbol.
  const auto& sum = std::get<ast::Binary>(inst.sum->node);
  const auto& times_w = std::get<ast::Binary>(sum.lhs->node);
  EXPECT_EQ(std::get<ast::NameRef>(times_w.rhs->node).symbol, inst.lets[0].symbol);
}

TEST(Instantiate, EachCallGetsItsOwnInstance) {
  auto a =
      analyze_text(case_2d("field m = 1\nfield n = 2\nfield s = 0\n"
                           "pair p(x) : scalar within 0.05 {\n  let y = x[j]\n  sum y\n}\n"
                           "step {\n  s = p(m) + p(n)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  ASSERT_EQ(a->program.pair_instances.size(), 2u);
  EXPECT_EQ(show(*a->program.pair_instances[0].lets[0].value), "m[j]");
  EXPECT_EQ(show(*a->program.pair_instances[1].lets[0].value), "n[j]");
  EXPECT_NE(a->program.pair_instances[0].lets[0].symbol,
            a->program.pair_instances[1].lets[0].symbol);
  EXPECT_EQ(show(*a->program.pair_instances[1].within), "0.05");
  EXPECT_EQ(a->program.pair_instances[1].within_kind, ast::WithinKind::expr);
}

TEST(Instantiate, PairCallsInsideFunctionsAreInstantiatedPerExpansion) {
  auto a = analyze_text(
      case_2d("field m = 1\nfield s = 0\npair p(x) : scalar within all {\n  sum x[j]\n}\n"
              "fn twice(x) = 2 * p(x)\nstep {\n  s = twice(m) + twice(s)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  ASSERT_EQ(a->program.pair_instances.size(), 2u);
  EXPECT_EQ(a->program.pair_instances[0].within_kind, ast::WithinKind::all);
  EXPECT_EQ(show(*a->program.pair_instances[0].sum), "m[j]");
  EXPECT_EQ(show(*a->program.pair_instances[1].sum), "s[j]");
}

TEST(Instantiate, FnBodiesMayTakeTheirParametersAtASide) {
  auto a =
      analyze_text(case_2d("field m = 1\nfield s = 0\nfn diff(x) = x[j] - x[i]\n"
                           "pair p(y) : scalar within cell {\n  sum diff(y * 2)\n}\n"
                           "step {\n  s = p(m)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(show(*a->program.pair_instances[0].sum), "diff((m * 2)){((m[j] * 2) - (m[i] * 2))}");
}

TEST(Instantiate, PairArgumentsArePure) {
  auto a =
      analyze_text(case_2d("field m = 1\nfn noisy(x) = x * rand(0, 1)\n"
                           "pair p(x) : scalar within cell {\n  sum x[j]\n}\n"
                           "step {\n  m = p(noisy(m))\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "an argument of the pair interaction 'p' cannot contain rand()");
  EXPECT_TRUE(a->program.pair_instances.empty());
}

TEST(Instantiate, ModulePairsReadTheirOwnConstants) {
  auto a = analyze_text(case_2d("use lib\nfield m = 1\nstep {\n  m = lib.dens(m) + dens(m)\n}\n"),
                        {{"lib",
                          "const h = 0.05\npair dens(m) : scalar within 2 * h {\n"
                          "  sum m[j] * kernel(cubic, d_ij, 2 * h)\n}\n"}});
  ASSERT_TRUE(a->ok) << a->render();
  ASSERT_EQ(a->program.pair_instances.size(), 2u);
  const int h = a->program.find("lib.h");
  ASSERT_GE(h, 0);
  const auto& within = std::get<ast::Binary>(a->program.pair_instances[1].within->node);
  EXPECT_EQ(std::get<ast::NameRef>(within.rhs->node).symbol, h);
}

TEST(Instantiate, ParametersPassedOnThroughFunctionsAreCheckedPerCallSite) {
  auto a =
      analyze_text(case_2d("field m = 1\nfield s = 0\nfn twice(x) = 2 * x\n"
                           "pair p(y) : scalar within cell {\n  sum twice(y)\n}\n"
                           "step {\n  s = p(1) + p(m)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "this argument of 'p' is per-particle, but the pair body uses 'y' without [i] or [j]");
}

}  // namespace naut::test

#include "parse/parse.hpp"

namespace naut::test {

// An AST front end may leave a pair's shape undeclared (Shape::unknown): each call then takes
// the shape of its summand.
TEST(Instantiate, UndeclaredPairShapesAreInferredPerCall) {
  SourceManager sources;
  Diagnostics diags(sources);
  const auto file = sources.add(
      "case.ntl", case_2d("field s = 1\nfield v : vector = 0\npair g(A) : scalar within cell {\n"
                          "  sum A[j] * d_ij\n}\nstep {\n  s = g(s)\n  v = g(v)\n}\n"));
  ast::Program program;
  program.modules.push_back(parse_module(file, diags));
  ASSERT_FALSE(diags.has_errors()) << diags.render();
  for (auto& item : program.modules[0].items)
    if (auto* p = std::get_if<ast::PairDecl>(&item.node)) p->result = Shape::unknown;
  ASSERT_TRUE(analyze(program, sources, diags, {})) << diags.render();
  ASSERT_EQ(program.pair_instances.size(), 2u);
  EXPECT_EQ(program.pair_instances[0].result, Type::scalar(Locality::per_particle));
  EXPECT_EQ(program.pair_instances[1].result, Type::vector(2, Locality::per_particle));
}

}  // namespace naut::test
