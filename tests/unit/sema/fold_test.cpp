// fold_constants and the evaluator.
#include <gtest/gtest.h>

#include <cmath>

#include "sema/kernels.hpp"
#include "sema_test_util.hpp"

namespace naut::test {

namespace {
double value_of(const Analysis& a, const std::string& name, std::size_t k = 0) {
  const auto& v = a.symbol(name).value;
  return v ? v->v[k] : NAN;
}
}  // namespace

TEST(Fold, ConstsFold) {
  auto a = analyze_text(case_3d(
      "const R = 0.004\nconst mass = 7850 * 4/3 * R^3 * pi\nconst g = [0, 0, -9.81] * 2\n"
      "const A = [[2, 0, 0], [0, 4, 0], [1, 0, 1]]\nconst Ai = inverse(A)\nconst d = det(A) + "
      "trace(A)\n"
      "const n = norm(cross(e_x, e_y)) + dot(g, e_z) + g.z\nconst b = 1 < 2 and not (2 == 3)\n"
      "const c = b ? 10 : 20\nconst m = max(2, 3) + mod(-1, 3) + elem(A, 2, 0) + sign(-3) + "
      "round(2.5)\n"
      "field s = mass + d + n + c + m + elem(Ai, 0, 0)\nstep {\n  s = s\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_DOUBLE_EQ(value_of(*a, "mass"), 7850 * 4.0 / 3 * std::pow(0.004, 3) * M_PI);
  EXPECT_EQ(a->symbol("g").value->type.shape, Shape::vector);
  EXPECT_DOUBLE_EQ(value_of(*a, "g", 2), -19.62);
  EXPECT_DOUBLE_EQ(value_of(*a, "Ai", 0), 0.5);
  EXPECT_DOUBLE_EQ(value_of(*a, "Ai", 4), 0.25);
  EXPECT_DOUBLE_EQ(value_of(*a, "Ai", 6), -0.5);
  EXPECT_DOUBLE_EQ(value_of(*a, "d"), 8 + 7);
  EXPECT_DOUBLE_EQ(value_of(*a, "n"), 1 - 19.62 - 19.62);
  EXPECT_EQ(value_of(*a, "b"), 1.0);
  EXPECT_EQ(a->symbol("b").value->type.shape, Shape::boolean);
  EXPECT_EQ(value_of(*a, "c"), 10.0);
  EXPECT_DOUBLE_EQ(value_of(*a, "m"), 3 + 2 + 1 - 1 + 3);
}

TEST(Fold, KernelCallsFoldWithTheRuntimeFormulas) {
  auto a = analyze_text(
      case_2d("const w = kernel(cubic, 0, 0.2)\nconst dw = kernel_deriv(Wp52220, 0.05, 0.2)\n"
              "const f = kernel_deriv_over_d(wendland_c2, 0.05, 0.2)\n"
              "field s = w + dw + f\nstep {\n  s = s\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_DOUBLE_EQ(value_of(*a, "w"), sema::kernel_value({sema::KernelFamily::cubic, 2}, 0, 0.2));
  EXPECT_DOUBLE_EQ(value_of(*a, "dw"),
                   sema::kernel_derivative({sema::KernelFamily::wendland_c2, 2}, 0.05, 0.2));
  EXPECT_GT(value_of(*a, "w"), 0);
  // (dW/dd) / d: the derivative over the distance, from the runtime's dw_over_d.
  EXPECT_DOUBLE_EQ(value_of(*a, "f"),
                   sema::kernel_derivative_over_d({sema::KernelFamily::wendland_c2, 2}, 0.05, 0.2));
  EXPECT_NEAR(value_of(*a, "f") * 0.05, value_of(*a, "dw"), 1e-12 * std::abs(value_of(*a, "dw")));
}

TEST(Fold, ParamsKeepTheirDefaultAndStayRunTimeValues) {
  auto a =
      analyze_text(case_2d("const k = 2\nparam mu = 0.1 * k\nparam nu = mu + 1\nvar A = nu * 2\n"
                           "field s = mu\nstep {\n  s = s * nu + A\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_DOUBLE_EQ(value_of(*a, "mu"), 0.2);
  EXPECT_DOUBLE_EQ(value_of(*a, "nu"), 1.2);
  EXPECT_DOUBLE_EQ(value_of(*a, "A"), 2.4);
  EXPECT_EQ(a->symbol("nu").type.locality, Locality::param);
  EXPECT_EQ(a->symbol("s").init->type.locality, Locality::param);  // not folded into code
}

TEST(Fold, ErrorsInConstantsAreReportedAtTheirSource) {
  auto a =
      analyze_text(case_2d("const z = 2 - 2\nconst a = 1 / z\nconst b = a + 1\nconst c = asin(2)\n"
                           "field s = b + c\nstep {\n  s = s\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 2u) << a->render();
  EXPECT_EQ(e[0], "division by zero");
  EXPECT_EQ(e[1], "asin() of a number outside [-1, 1] (2)");
  EXPECT_FALSE(a->symbol("a").value);
  EXPECT_FALSE(a->symbol("b").value);  // no second report for what follows from it
  EXPECT_TRUE(a->symbol("z").value);
}

TEST(Fold, EveryConstHasAValueOnSuccess) {
  auto a = analyze_text(
      case_2d("use lib\nconst x = lib.y * 2 + twice(3)\nfield s = x\nstep {\n  s = s\n}\n"),
      {{"lib", "const y = 4\nfn twice(v) = 2 * v\n"}});
  ASSERT_TRUE(a->ok) << a->render();
  for (const auto& s : a->program.symbols) {
    if (s.kind == ast::SymbolKind::const_) {
      EXPECT_TRUE(s.value) << s.name;
    }
  }
  EXPECT_DOUBLE_EQ(value_of(*a, "x"), 14);
}

}  // namespace naut::test

namespace naut::test {

TEST(Fold, KernelArgumentsAreCanonicalKernelNames) {
  auto a =
      analyze_text(case_2d("const K = wendland_c2\nfn W() = K\nfield m = 1\n"
                           "pair p(m) : scalar within cell {\n  sum m[j] * kernel(K, d_ij, 0.1) * "
                           "kernel(W(), d_ij, 0.1)\n}\n"
                           "step {\n  m = p(m)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(show(*a->program.pair_instances[0].sum),
            "((m[j] * kernel(wendland_c2_2d, d_ij, 0.1)) * kernel(wendland_c2_2d, d_ij, 0.1))");
  EXPECT_EQ(a->symbol("K").value->scalar(), sema::kernel_id({sema::KernelFamily::wendland_c2, 2}));
  EXPECT_EQ(a->symbol("wendland_c2_2d").kind, ast::SymbolKind::kernel);
}

}  // namespace naut::test
