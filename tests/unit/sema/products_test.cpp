// dot() and outer() on every shape combination the typer accepts: the inferred shape, the
// compile-time fold and the runtime overload (nrt/tensor.hpp) agree, and the others are errors;
// eigvals() (nrt/linalg.hpp, Eigen).
#include <gtest/gtest.h>

#include "nrt/linalg.hpp"
#include "nrt/tensor.hpp"
#include "sema_test_util.hpp"

namespace naut::test {
namespace {

// M = [[1, 2, 3], [4, 5, 6], [7, 8, 10]], N = [[2, 0, 1], [0, 3, 0], [1, 0, 4]],
// u = [1, -2, 3], w = [0.5, 4, -1], s = 2.5.
const char* kConsts =
    "const M = [[1, 2, 3], [4, 5, 6], [7, 8, 10]]\nconst N = [[2, 0, 1], [0, 3, 0], [1, 0, 4]]\n"
    "const u = [1, -2, 3]\nconst w = [0.5, 4, -1]\nconst s = 2.5\n";
const nrt::Mat<3> M{{{1, 2, 3}, {4, 5, 6}, {7, 8, 10}}}, N{{{2, 0, 1}, {0, 3, 0}, {1, 0, 4}}};
const nrt::Vec<3> u{1, -2, 3}, w{0.5, 4, -1};
const double s = 2.5;

std::vector<double> flat(double x) {
  return {x};
}
std::vector<double> flat(const nrt::Vec<3>& v) {
  return {v[0], v[1], v[2]};
}
std::vector<double> flat(const nrt::Mat<3>& a) {
  std::vector<double> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(a.m[r][c]);
  return out;
}

struct Product {
  const char* expr;
  Shape shape;
  std::vector<double> runtime;
};

TEST(Products, EveryAcceptedShapeHasAFoldAndARuntimeOverload) {
  const Product cases[] = {
      {"dot(u, w)", Shape::scalar, flat(nrt::dot(u, w))},
      {"dot(M, u)", Shape::vector, flat(nrt::dot(M, u))},
      {"dot(u, M)", Shape::vector, flat(nrt::dot(u, M))},
      {"dot(M, N)", Shape::matrix, flat(nrt::dot(M, N))},
      {"outer(u, w)", Shape::matrix, flat(nrt::outer(u, w))},
      {"outer(s, u)", Shape::vector, flat(nrt::outer(s, u))},
      {"outer(u, s)", Shape::vector, flat(nrt::outer(u, s))},
      {"outer(s, M)", Shape::matrix, flat(nrt::outer(s, M))},
      {"outer(M, s)", Shape::matrix, flat(nrt::outer(M, s))},
      {"outer(s, s)", Shape::scalar, flat(nrt::outer(s, s))},
  };
  for (const Product& p : cases) {
    auto a = analyze_text(case_3d(std::string(kConsts) + "const x = " + p.expr +
                                  "\nfield f = x\nstep {\n  f = f\n}\n"));
    ASSERT_TRUE(a->ok) << p.expr << "\n" << a->render();
    const auto& x = a->symbol("x");
    EXPECT_EQ(x.type.shape, p.shape) << p.expr;
    ASSERT_TRUE(x.value) << p.expr;
    ASSERT_EQ(static_cast<std::size_t>(x.value->type.components()), p.runtime.size()) << p.expr;
    for (std::size_t k = 0; k < p.runtime.size(); ++k)
      EXPECT_EQ(x.value->v[k], p.runtime[k]) << p.expr << " component " << k;
  }
  // The forms by hand: M u, u^T M = M^T u, the matrix product.
  EXPECT_EQ(flat(nrt::dot(M, u)), (std::vector<double>{6, 12, 21}));
  EXPECT_EQ(flat(nrt::dot(u, M)), (std::vector<double>{14, 16, 21}));
  EXPECT_EQ(flat(nrt::dot(M, N)), flat(M * N));
  EXPECT_EQ(flat(nrt::outer(s, u)), (std::vector<double>{2.5, -5, 7.5}));
}

TEST(Products, EigvalsAreTheSymmetricPartsEigenvaluesAscending) {
  // [[2, 1, 0], [1, 2, 0], [0, 0, 5]] has eigenvalues 1, 3, 5; N's symmetric part is N itself.
  const nrt::Vec<3> e = nrt::eigvals(nrt::Mat<3>{{{2, 1, 0}, {1, 2, 0}, {0, 0, 5}}});
  EXPECT_NEAR(e[0], 1.0, 1e-14);
  EXPECT_NEAR(e[1], 3.0, 1e-14);
  EXPECT_NEAR(e[2], 5.0, 1e-14);
  // Only the symmetric part counts: [[0, 2], [0, 0]] → [[0, 1], [1, 0]] → -1, 1.
  const nrt::Vec<2> f = nrt::eigvals(nrt::Mat<2>{{{0, 2}, {0, 0}}});
  EXPECT_NEAR(f[0], -1.0, 1e-15);
  EXPECT_NEAR(f[1], 1.0, 1e-15);
  EXPECT_EQ(nrt::eigvals(nrt::Mat<1>{{{4}}})[0], 4.0);
  // The compile-time fold uses the same code.
  auto a = analyze_text(
      case_3d(std::string(kConsts) + "const x = eigvals(N)\nfield f = x\nstep {\n  f = f\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& x = a->symbol("x");
  EXPECT_EQ(x.type.shape, Shape::vector);
  ASSERT_TRUE(x.value);
  EXPECT_EQ(std::vector<double>(x.value->v.begin(), x.value->v.begin() + 3), flat(nrt::eigvals(N)));
  auto bad = analyze_text(case_3d(std::string(kConsts) + "const y = eigvals(u)\n"));
  ASSERT_FALSE(bad->errors().empty());
  EXPECT_EQ(bad->errors()[0], "eigvals() needs a matrix, not a vector");
}

TEST(Products, PerParticleOperandsHaveTheSameShapes) {
  auto a = analyze_text(
      case_3d("field A : matrix = identity()\nfield v : vector = [1, 2, 3]\nfield c = 1\n"
              "step {\n  v = dot(A, v) + dot(v, A) + outer(c, v) + outer(v, c)\n"
              "  A = dot(A, A) + outer(c, A) + outer(v, v)\n  c = dot(v, v) + outer(c, c)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->rhs(0).type, Type::vector(3, Locality::per_particle));
  EXPECT_EQ(a->rhs(1).type, Type::matrix(3, Locality::per_particle));
  EXPECT_EQ(a->rhs(2).type, Type::scalar(Locality::per_particle));
}

TEST(Products, OtherShapesAreErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"dot(u, s)", "dot() needs vectors or matrices, not a scalar"},
      {"dot(s, M)", "dot() needs vectors or matrices, not a scalar"},
      {"dot(u, u > 0)", "'>' compares scalars, not vectors"},
      {"outer(u, M)",
       "outer() with a matrix would be a third-order tensor, which .ntl does not "
       "have"},
      {"outer(M, N)",
       "outer() with a matrix would be a third-order tensor, which .ntl does not "
       "have"},
      {"outer(1 > 0, u)", "outer() needs scalars or vectors, not a boolean"},
  };
  for (const auto& [expr, message] : cases) {
    auto a = analyze_text(case_3d(std::string(kConsts) + "const x = " + expr + "\n"));
    ASSERT_FALSE(a->errors().empty()) << expr;
    EXPECT_EQ(a->errors()[0], message) << expr;
  }
}

}  // namespace
}  // namespace naut::test
