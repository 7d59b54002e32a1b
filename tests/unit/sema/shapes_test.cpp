// check_shapes: inferred types and shape errors.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

namespace {
/// The type of the right side of the last equation of a 3-D case with the given declarations.
std::unique_ptr<Analysis> typed(const std::string& decls, const std::string& lhs,
                                const std::string& rhs) {
  return analyze_text(case_3d(decls + "step {\n  " + lhs + " = " + rhs + "\n}\n"));
}
const std::string kDecls =
    "field s = 1\nfield v : vector = 0\nfield A : matrix = 0\nvar g = 0\nparam p = 1\nconst k = "
    "2\n";
}  // namespace

TEST(Shapes, ProductsFollowTheLinearAlgebraRules) {
  struct Case {
    const char* lhs;
    const char* rhs;
    Type type;
  } cases[] = {
      {"v", "s * v", Type::vector(3, Locality::per_particle)},
      {"v", "v * k", Type::vector(3, Locality::per_particle)},
      {"v", "A * v", Type::vector(3, Locality::per_particle)},
      {"A", "A * A", Type::matrix(3, Locality::per_particle)},
      {"A", "outer(v, v) / s", Type::matrix(3, Locality::per_particle)},
      {"s", "dot(v, v) + norm(v) + trace(A) + det(A) + v.z", Type::scalar(Locality::per_particle)},
      {"g", "k * p + g", Type::scalar(Locality::global)},
      {"A", "transpose(inverse(A)) + identity()", Type::matrix(3, Locality::per_particle)},
      {"v", "cross(v, e_z) + normalize(v) + emul(v, v) - ediv(v, [1, 2, 3])",
       Type::vector(3, Locality::per_particle)},
      {"v", "max(v, 0) + min(1, v) + clamp(v, 0, 1) + abs(v) + pow(v, 2)",
       Type::vector(3, Locality::per_particle)},
      {"s", "if(s > 0 and not (s == 2), s, -s) + (v != v ? 1 : 0)",
       Type::scalar(Locality::per_particle)},
  };
  for (const auto& c : cases) {
    auto a = typed(kDecls, c.lhs, c.rhs);
    ASSERT_TRUE(a->ok) << c.rhs << "\n" << a->render();
    EXPECT_EQ(a->rhs(0).type, c.type) << c.rhs;
  }
}

TEST(Shapes, LocalityIsTheLargestOperand) {
  auto a = typed(kDecls, "s", "k + p + g + s");
  ASSERT_TRUE(a->ok) << a->render();
  const auto& outer = std::get<ast::Binary>(a->rhs(0).node);
  const auto& kpg = std::get<ast::Binary>(outer.lhs->node);
  const auto& kp = std::get<ast::Binary>(kpg.lhs->node);
  EXPECT_EQ(kp.lhs->type.locality, Locality::constant);
  EXPECT_EQ(kp.rhs->type.locality, Locality::param);
  EXPECT_EQ(kpg.lhs->type.locality, Locality::param);
  EXPECT_EQ(outer.lhs->type.locality, Locality::global);
  EXPECT_EQ(a->rhs(0).type.locality, Locality::per_particle);
}

TEST(Shapes, RandIsPerParticleAndReductionsAreGlobal) {
  auto a = analyze_text(
      case_2d("field c = rand(0, 1)\nvar M = 0\nstep {\n  M = sum(c * r).x + mean(c)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->symbol("c").init->type, Type::scalar(Locality::per_particle));
  EXPECT_EQ(a->rhs(0).type, Type::scalar(Locality::global));
}

TEST(Shapes, FieldShapesAreDeclaredOrInferred) {
  auto a =
      analyze_text(case_2d("field v : vector = 0\nfield w = [1, 2]\nfield M : matrix = 2\n"
                           "field u = v\nstep {\n  v = w + u\n  M = M\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->symbol("v").type, Type::vector(2, Locality::per_particle));
  EXPECT_EQ(a->symbol("w").type, Type::vector(2, Locality::per_particle));
  EXPECT_EQ(a->symbol("M").type, Type::matrix(2, Locality::per_particle));
  EXPECT_EQ(a->symbol("u").type, Type::vector(2, Locality::per_particle));
}

TEST(Shapes, GlobalsTakeTheirInitialValuesShape) {
  auto a =
      analyze_text(case_2d("const g = [0, -9.81]\nparam mu = 0.1\nvar V = [0, 0]\n"
                           "field v : vector = g\nstep {\n  v = v + (g + V) * mu\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->symbol("g").type, Type::vector(2, Locality::constant));
  EXPECT_EQ(a->symbol("mu").type, Type::scalar(Locality::param));
  EXPECT_EQ(a->symbol("V").type, Type::vector(2, Locality::global));
}

TEST(Shapes, OnlyAConstantScalarBroadcasts) {
  auto a = analyze_text(case_2d("field s = 1\nfield v : vector = s\nstep {\n  v = v\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "field 'v' is declared vector, but its initial value is a scalar "
            "(only a constant scalar broadcasts)");
}

TEST(Shapes, EachMistakeIsReportedOnce) {
  // The product is wrong; the sum, the function and the equation that contain it stay silent.
  auto a = typed(kDecls, "s", "sqrt((v * v) + 1).x + s");
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "cannot multiply two vectors; use dot(a, b), outer(a, b) or emul(a, b)");
  EXPECT_EQ(a->rhs(0).type.shape, Shape::unknown);
}

TEST(Shapes, OperatorErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"v + s", "cannot add a vector and a scalar"},
      {"s / v", "the divisor must be a scalar, not a vector"},
      {"v ^ 2", "'^' needs a scalar base, not a vector"},
      {"v < s", "'<' compares scalars, not vectors"},
      {"v == s", "'==' compares values of the same shape, not a vector and a scalar"},
      {"-(s > 1)", "cannot negate a boolean; use 'not'"},
      {"v * A", "cannot multiply a vector by a matrix; write transpose(A) * v"},
      {"dot(v, s)", "dot() needs vectors or matrices, not a scalar"},
      {"norm(A)", "norm() needs a vector, not a matrix"},
      {"det(v)", "det() needs a matrix, not a vector"},
      {"perp(v)", "perp() exists only in 2-D; in 3-D use cross(a, b)"},
      {"A.x", "'.x' needs a vector, but this is a matrix"},
      {"max(v, A)",
       "max() needs arguments of the same shape (or one scalar), not a vector and a matrix"},
      {"emul(v, s)", "emul() needs arguments of the same shape, not a vector and a scalar"},
      {"rand(v, 1)", "the lower bound of rand() must be a scalar, not a vector"},
      {"[1, 2]", "a vector has 3 components in a 3-D case, but this one has 2"},
  };
  for (const auto& [rhs, message] : cases) {
    auto a = typed(kDecls, "s", rhs);
    ASSERT_FALSE(a->errors().empty()) << rhs;
    EXPECT_EQ(a->errors()[0], message) << rhs;
  }
}

TEST(Shapes, EquationSidesHaveEqualShapes) {
  auto a = typed(kDecls, "v", "s");
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "cannot assign a scalar to field 'v', which is a vector");
}

TEST(Shapes, ReductionsOfVectorsSumButDoNotCompare) {
  auto ok = analyze_text(
      case_2d("field v : vector = 0\nvar V = [0, 0]\nstep {\n  V = sum(v) + mean(v)\n}\n"));
  EXPECT_TRUE(ok->ok) << ok->render();
  auto bad = analyze_text(case_2d("field v : vector = 0\nvar V = 0\nstep {\n  V = min(v)\n}\n"));
  ASSERT_EQ(bad->errors().size(), 1u) << bad->render();
  EXPECT_EQ(bad->errors()[0],
            "min() over all particles needs a scalar, not a vector; for the "
            "element-wise min write min(a, b)");
}

TEST(Shapes, IntegratorsNeedMatchingShapes) {
  auto a = analyze_text(
      case_2d("field v : vector = 0\nfield a = 0\nstep {\n  v = euler(v, a, dt)\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "euler() needs values of the same shape, not a vector and a scalar");
}

TEST(Shapes, APairWithoutADeclaredShapeTakesItsSummandsAtEachCall) {
  const std::string pair = "pair grad(A) within cell {\n  sum outer(A[j] - A[i], n_ij)\n}\n";
  auto a = typed(kDecls + pair, "v", "grad(s)");
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->rhs(0).type, Type::vector(3, Locality::per_particle));
  a = typed(kDecls + pair, "A", "grad(v)");
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->rhs(0).type, Type::matrix(3, Locality::per_particle));
  a = typed(kDecls + pair, "s", "grad(s)");
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "cannot assign a vector to field 's', which is a scalar");
  a = typed(kDecls + pair, "s", "grad(A)");  // the summand itself is wrong: one error, there
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_NE(a->errors()[0].find("third-order tensor"), std::string::npos) << a->render();
}

}  // namespace naut::test
