// check_locality: where values live and where calls may appear.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

TEST(Locality, VarsTakePerParticleValuesThroughReductions) {
  auto ok = analyze_text(case_2d("field m = 1\nvar M = 0\nstep {\n  M = sum(m) / max(m) + M\n}\n"));
  EXPECT_TRUE(ok->ok) << ok->render();
  auto bad = analyze_text(case_2d("field m = 1\nvar M = 0\nstep {\n  M = 2 * (m + M)\n}\n"));
  ASSERT_EQ(bad->errors().size(), 1u) << bad->render();
  EXPECT_EQ(bad->errors()[0],
            "var 'M' cannot take a per-particle value, but 'm' is a field; use a "
            "reduction: sum(…), mean(…), max(…) or min(…)");
}

TEST(Locality, TheCulpritIsFoundThroughFunctions) {
  auto a =
      analyze_text(case_2d("field m = 1\nvar M = 0\nfn twice(x) = 2 * x\nfn pos() = r.x\n"
                           "step {\n  M = twice(M) + pos()\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "var 'M' cannot take a per-particle value, but 'r' is per-particle; "
            "use a reduction: sum(…), mean(…), max(…) or min(…)");
}

TEST(Locality, WhereOfAVarEquationIsGlobal) {
  auto ok = analyze_text(case_2d(
      "field m = 1\nvar M = 0\nstep {\n  M = 1 where t > 0.5\n  m = 2 where gid == 0\n}\n"));
  EXPECT_TRUE(ok->ok) << ok->render();
  auto bad = analyze_text(case_2d("field m = 1\nvar M = 0\nstep {\n  M = 1 where m > 0\n}\n"));
  ASSERT_EQ(bad->errors().size(), 1u) << bad->render();
  EXPECT_EQ(bad->errors()[0],
            "the condition of an equation for var 'M' must be global, but 'm' is a field");
}

TEST(Locality, ConstsAndParams) {
  auto a =
      analyze_text(case_2d("param mu = 1\nparam nu = 2 * mu\nvar A = 1\nconst k = mu\nparam q = A\n"
                           "field c = k + nu + q\nstep {\n  c = c\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 2u) << a->render();
  EXPECT_EQ(e[0], "const 'k' must be a compile-time constant, but 'mu' is a param");
  EXPECT_EQ(e[1], "param 'q' can only depend on consts and params, but 'A' is a var");
}

TEST(Locality, PairQuantitiesOnlyInsidePairBodies) {
  auto a = analyze_text(case_2d("field m = 1\nstep {\n  m = m[i] + n_ij.x\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 2u) << a->render();
  EXPECT_EQ(e[0], "'m[i]' can only be used inside a pair body");
  EXPECT_EQ(e[1], "'n_ij' is only defined inside a pair body");
}

TEST(Locality, PairBodiesSubscriptPerParticleValues) {
  auto a = analyze_text(
      case_2d("field m = 1\npair p() : scalar within cell {\n  sum m + id[j] + r.x\n}\n"
              "step {\n  m = p()\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 2u) << a->render();
  EXPECT_EQ(e[0], "'m' is per-particle: inside a pair body write 'm[i]' or 'm[j]'");
  EXPECT_EQ(e[1], "'r' is per-particle: inside a pair body write 'r[i]' or 'r[j]'");
}

TEST(Locality, UnsubscriptedParametersNeedGlobalArgumentsPerCallSite) {
  auto a = analyze_text(
      case_2d("field m = 1\nvar A = 1\npair p(x) : scalar within cell {\n  sum x * m[j]\n}\n"
              "step {\n  m = p(2 * A)\n  m = p(m)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "this argument of 'p' is per-particle, but the pair body uses 'x' without [i] or [j]");
  const auto& d = a->diags->all();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].range.line, 17u);  // the second call
  EXPECT_EQ(d[1].message, "'x' is used here; write 'x[i]' or 'x[j]'");
  EXPECT_EQ(d[1].range.line, 13u);  // the use in the sum
}

TEST(Locality, CallsOnlyWhereTheyAreAllowed) {
  auto a =
      analyze_text(case_2d("field m = 1\nfield n = sum(m)\nfield v : vector = euler(r, r, 1)\n"
                           "pair p(m) : scalar within cell {\n  sum m[j] * rand(0, 1)\n}\n"
                           "field q = p(m)\nstep {\n  m = p(m) + n + v.x + q\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 4u) << a->render();
  EXPECT_EQ(e[0], "a reduction (sum) cannot be used in the initial value of a field");
  EXPECT_EQ(e[1], "the integrator euler() can only be used on the right side of a step equation");
  EXPECT_EQ(e[2], "rand() cannot be used inside a pair interaction");
  EXPECT_EQ(e[3],
            "the pair interaction 'p' cannot be used in the initial value of a field; only in step "
            "equations");
}

TEST(Locality, HistoryIntegratorsNeedAStoredValue) {
  auto ok =
      analyze_text(case_2d("field v : vector = 0\nfield a : vector = 0\n"
                           "step {\n  v = corrector(v, a, dt)\n  v = verlet_v(v, a, dt)\n  r = "
                           "verlet_r(r, v, a, dt)\n}\n"));
  EXPECT_TRUE(ok->ok) << ok->render();
  auto bad =
      analyze_text(case_2d("field v : vector = 0\nstep {\n  v = corrector(v + v, v, dt)\n}\n"));
  ASSERT_EQ(bad->errors().size(), 1u) << bad->render();
  EXPECT_EQ(bad->errors()[0],
            "the first argument of corrector() must be a field, a var or r: it uses "
            "the value before its last assignment");
}

}  // namespace naut::test
