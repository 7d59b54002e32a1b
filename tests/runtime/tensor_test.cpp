// nrt::Vec / nrt::Mat arithmetic and the element-wise math functions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nrt/integrators.hpp"
#include "nrt/math.hpp"
#include "nrt/tensor.hpp"

namespace {

using nrt::Mat;
using nrt::Vec;

TEST(Tensor, VecArithmetic) {
  const Vec<3> a{{1, 2, 3}}, b{{4, -5, 6}};
  EXPECT_EQ(a + b, (Vec<3>{{5, -3, 9}}));
  EXPECT_EQ(a - b, (Vec<3>{{-3, 7, -3}}));
  EXPECT_EQ(-a, (Vec<3>{{-1, -2, -3}}));
  EXPECT_EQ(2.0 * a, (Vec<3>{{2, 4, 6}}));
  EXPECT_EQ(a * 2.0, (Vec<3>{{2, 4, 6}}));
  EXPECT_EQ(a / 2.0, (Vec<3>{{0.5, 1, 1.5}}));
  EXPECT_DOUBLE_EQ(nrt::dot(a, b), 4 - 10 + 18);
  EXPECT_EQ(nrt::cross(a, b), (Vec<3>{{2.0 * 6 - 3 * -5, 3.0 * 4 - 1 * 6, 1.0 * -5 - 2 * 4}}));
  EXPECT_EQ(nrt::perp(Vec<2>{{3, 4}}), (Vec<2>{{-4, 3}}));
  EXPECT_DOUBLE_EQ(nrt::norm(Vec<2>{{3, 4}}), 5.0);
  EXPECT_EQ(nrt::normalize(Vec<2>{{3, 4}}), (Vec<2>{{0.6, 0.8}}));
  EXPECT_EQ(nrt::normalize(Vec<3>{}), Vec<3>{});
  EXPECT_EQ(nrt::emul(a, b), (Vec<3>{{4, -10, 18}}));
  EXPECT_EQ(nrt::ediv(a, Vec<3>{{2, 4, 8}}), (Vec<3>{{0.5, 0.5, 0.375}}));
  EXPECT_EQ(Vec<3>::splat(7), (Vec<3>{{7, 7, 7}}));
  EXPECT_EQ(Vec<3>::unit(1), (Vec<3>{{0, 1, 0}}));
  EXPECT_EQ(nrt::vec(1.0, 2.0), (Vec<2>{{1, 2}}));
  Vec<2> c{{1, 1}};
  c += Vec<2>{{1, 2}};
  c -= Vec<2>{{0.5, 0.5}};
  c *= 2;
  c /= 4;
  EXPECT_EQ(c, (Vec<2>{{0.75, 1.25}}));
  EXPECT_NE(a, b);
}

TEST(Tensor, MatArithmetic) {
  const Mat<2> A{{{1, 2}, {3, 4}}}, B{{{0, 1}, {1, 0}}};
  EXPECT_EQ(A * B, (Mat<2>{{{2, 1}, {4, 3}}}));
  EXPECT_EQ(A * (Vec<2>{{1, 1}}), (Vec<2>{{3, 7}}));
  EXPECT_EQ(A + B, (Mat<2>{{{1, 3}, {4, 4}}}));
  EXPECT_EQ(A - B, (Mat<2>{{{1, 1}, {2, 4}}}));
  EXPECT_EQ(-A, (Mat<2>{{{-1, -2}, {-3, -4}}}));
  EXPECT_EQ(2.0 * A, A * 2.0);
  EXPECT_EQ(A / 2.0, (Mat<2>{{{0.5, 1}, {1.5, 2}}}));
  EXPECT_EQ(nrt::transpose(A), (Mat<2>{{{1, 3}, {2, 4}}}));
  EXPECT_DOUBLE_EQ(nrt::trace(A), 5);
  EXPECT_DOUBLE_EQ(nrt::det(A), -2);
  EXPECT_EQ(nrt::outer(Vec<2>{{1, 2}}, Vec<2>{{3, 4}}), (Mat<2>{{{3, 4}, {6, 8}}}));
  EXPECT_EQ(nrt::identity<2>(), (Mat<2>{{{1, 0}, {0, 1}}}));
  EXPECT_EQ(nrt::emul(A, A), (Mat<2>{{{1, 4}, {9, 16}}}));
  EXPECT_EQ(nrt::ediv(A, A), Mat<2>::splat(1));
  EXPECT_DOUBLE_EQ(A(1, 0), 3);
}

TEST(Tensor, InverseAndDeterminant) {
  const Mat<3> A{{{2, -1, 0.5}, {1, 3, -2}, {0.25, 4, 1}}};
  const Mat<3> I = A * nrt::inverse(A);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(I(r, c), r == c ? 1.0 : 0.0, 1e-14);
  EXPECT_NEAR(nrt::det(A), 2 * (3 + 8) + 1 * (1 + 0.5) + 0.5 * (4 - 0.75), 1e-13);
  const Mat<2> B{{{4, 7}, {2, 6}}};
  EXPECT_EQ(nrt::inverse(B), (Mat<2>{{{0.6, -0.7}, {-0.2, 0.4}}}));
  EXPECT_EQ(nrt::inverse(Mat<1>{{{4}}}), (Mat<1>{{{0.25}}}));
  EXPECT_DOUBLE_EQ(nrt::det(Mat<1>{{{-3}}}), -3);
}

TEST(Math, ElementWise) {
  EXPECT_EQ(nrt::abs(Vec<2>{{-1, 2}}), (Vec<2>{{1, 2}}));
  EXPECT_EQ(nrt::sqrt(Mat<2>{{{4, 9}, {16, 25}}}), (Mat<2>{{{2, 3}, {4, 5}}}));
  EXPECT_DOUBLE_EQ(nrt::cbrt(27.0), 3.0);
  EXPECT_DOUBLE_EQ(nrt::log10(1000.0), 3.0);
  EXPECT_EQ(nrt::floor(Vec<2>{{1.5, -1.5}}), (Vec<2>{{1, -2}}));
  EXPECT_EQ(nrt::ceil(Vec<2>{{1.5, -1.5}}), (Vec<2>{{2, -1}}));
  EXPECT_EQ(nrt::round(Vec<2>{{2.5, -2.5}}), (Vec<2>{{3, -3}}));
  EXPECT_EQ(nrt::sign(Vec<3>{{-2, 0, 5}}), (Vec<3>{{-1, 0, 1}}));
  EXPECT_DOUBLE_EQ(nrt::mod(-1.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(nrt::mod(7.5, 2.0), 1.5);
  EXPECT_EQ(nrt::min(Vec<2>{{1, 5}}, Vec<2>{{3, 2}}), (Vec<2>{{1, 2}}));
  EXPECT_EQ(nrt::max(Vec<2>{{1, 5}}, 2.0), (Vec<2>{{2, 5}}));
  EXPECT_EQ(nrt::clamp(Vec<3>{{-1, 0.5, 3}}, 0.0, 1.0), (Vec<3>{{0, 0.5, 1}}));
  EXPECT_DOUBLE_EQ(nrt::clamp(5.0, 0.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(nrt::atan2(1.0, 1.0), std::atan(1.0));
  EXPECT_EQ(nrt::pow(Vec<2>{{2, 3}}, 2.0), (Vec<2>{{4, 9}}));
  EXPECT_DOUBLE_EQ(nrt::ipow(3.0, 4), 81.0);
  EXPECT_DOUBLE_EQ(nrt::ipow(2.0, -2), 0.25);
  EXPECT_DOUBLE_EQ(nrt::tanh(0.0) + nrt::sinh(0.0) + nrt::cosh(0.0), 1.0);
}

TEST(Math, NanPropagates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(nrt::min(nan, 1.0)));
  EXPECT_TRUE(std::isnan(nrt::min(1.0, nan)));
  EXPECT_TRUE(std::isnan(nrt::max(nan, 1.0)));
  EXPECT_TRUE(std::isnan(nrt::max(1.0, nan)));
  EXPECT_TRUE(std::isnan(nrt::clamp(nan, 0.0, 1.0)));
  EXPECT_TRUE(std::isnan(nrt::sign(nan)));
}

TEST(Integrators, Definitions) {
  const Vec<2> x{{1, 2}}, xd{{0.5, -1}}, a{{2, 2}}, ap{{0, 4}};
  EXPECT_EQ(nrt::euler(x, xd, 0.5), (Vec<2>{{1.25, 1.5}}));
  EXPECT_EQ(nrt::predictor(x, xd, 0.5), nrt::euler(x, xd, 0.5));
  EXPECT_EQ(nrt::corrector(x, xd, 2.0), (Vec<2>{{2, 0}}));
  EXPECT_EQ(nrt::verlet_r(x, xd, a, 1.0), (Vec<2>{{2.5, 2}}));
  EXPECT_EQ(nrt::verlet_v(x, a, ap, 1.0), (Vec<2>{{2, 5}}));
  EXPECT_DOUBLE_EQ(nrt::euler(1.0, 2.0, 0.25), 1.5);
}

}  // namespace
