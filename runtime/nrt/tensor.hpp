#pragma once
/// nrt::Vec<D>, nrt::Mat<D>: fixed-size vectors and row-major matrices of doubles for D = 1, 2, 3.
///
/// Needs: nothing but <cmath>. Plain aggregates (no constructors, no expression templates), so a
/// generated case compiles fast and `std::vector<Vec<D>>` is a contiguous array of n*D doubles
/// (the output writers rely on that). `Vec<D> v;` is uninitialised, `Vec<D>{}` is zero,
/// `Vec<3>{1, 2, 3}` / `nrt::vec(1.0, 2.0, 3.0)` set components; `Mat<2>{1, 2, 3, 4}` is
/// [[1, 2], [3, 4]].
/// Guarantees: every operation is component-wise IEEE arithmetic in a fixed order (no fused
/// reassociation), so results are reproducible; `v / s` divides each component (no reciprocal).
#include <cmath>
#include <cstddef>

namespace nrt {

template <int D>
struct Vec {
  static_assert(D >= 1 && D <= 3, "nrt::Vec supports 1, 2 and 3 dimensions");
  double c[D];

  constexpr double& operator[](int k) { return c[k]; }
  constexpr const double& operator[](int k) const { return c[k]; }
  /// Every component equal to `s` (the language's scalar broadcast).
  static constexpr Vec splat(double s) {
    Vec v{};
    for (int k = 0; k < D; ++k) v.c[k] = s;
    return v;
  }
  /// The unit vector along axis `k` (e_x, e_y, e_z).
  static constexpr Vec unit(int k) {
    Vec v{};
    v.c[k] = 1.0;
    return v;
  }
  constexpr Vec& operator+=(const Vec& b) {
    for (int k = 0; k < D; ++k) c[k] += b.c[k];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& b) {
    for (int k = 0; k < D; ++k) c[k] -= b.c[k];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int k = 0; k < D; ++k) c[k] *= s;
    return *this;
  }
  constexpr Vec& operator/=(double s) {
    for (int k = 0; k < D; ++k) c[k] /= s;
    return *this;
  }
};

template <int D>
struct Mat {
  static_assert(D >= 1 && D <= 3, "nrt::Mat supports 1, 2 and 3 dimensions");
  double m[D][D];

  constexpr double& operator()(int r, int c) { return m[r][c]; }
  constexpr const double& operator()(int r, int c) const { return m[r][c]; }
  static constexpr Mat splat(double s) {
    Mat a{};
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) a.m[r][c] = s;
    return a;
  }
  static constexpr Mat identity() {
    Mat a{};
    for (int k = 0; k < D; ++k) a.m[k][k] = 1.0;
    return a;
  }
  constexpr Mat& operator+=(const Mat& b) {
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] += b.m[r][c];
    return *this;
  }
  constexpr Mat& operator-=(const Mat& b) {
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] -= b.m[r][c];
    return *this;
  }
  constexpr Mat& operator*=(double s) {
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] *= s;
    return *this;
  }
  constexpr Mat& operator/=(double s) {
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] /= s;
    return *this;
  }
};

static_assert(sizeof(Vec<3>) == 3 * sizeof(double) && sizeof(Mat<3>) == 9 * sizeof(double));
static_assert(sizeof(Vec<2>) == 2 * sizeof(double) && sizeof(Mat<2>) == 4 * sizeof(double));

/// nrt::vec(x, y, z): a Vec of as many components as arguments.
template <class... T>
constexpr Vec<static_cast<int>(sizeof...(T))> vec(T... x) {
  return Vec<static_cast<int>(sizeof...(T))>{{static_cast<double>(x)...}};
}
template <int D>
constexpr Vec<D> unit(int k) {
  return Vec<D>::unit(k);
}
template <int D>
constexpr Mat<D> identity() {
  return Mat<D>::identity();
}

// ---- Vec arithmetic -------------------------------------------------------------------------
template <int D>
constexpr Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  return a += b;
}
template <int D>
constexpr Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  return a -= b;
}
template <int D>
constexpr Vec<D> operator-(Vec<D> a) {
  for (int k = 0; k < D; ++k) a.c[k] = -a.c[k];
  return a;
}
template <int D>
constexpr Vec<D> operator+(const Vec<D>& a) {
  return a;
}
template <int D>
constexpr Vec<D> operator*(Vec<D> a, double s) {
  return a *= s;
}
template <int D>
constexpr Vec<D> operator*(double s, Vec<D> a) {
  for (int k = 0; k < D; ++k) a.c[k] = s * a.c[k];
  return a;
}
template <int D>
constexpr Vec<D> operator/(Vec<D> a, double s) {
  return a /= s;
}
template <int D>
constexpr bool operator==(const Vec<D>& a, const Vec<D>& b) {
  for (int k = 0; k < D; ++k)
    if (!(a.c[k] == b.c[k])) return false;
  return true;
}
template <int D>
constexpr bool operator!=(const Vec<D>& a, const Vec<D>& b) {
  return !(a == b);
}

// ---- Mat arithmetic -------------------------------------------------------------------------
template <int D>
constexpr Mat<D> operator+(Mat<D> a, const Mat<D>& b) {
  return a += b;
}
template <int D>
constexpr Mat<D> operator-(Mat<D> a, const Mat<D>& b) {
  return a -= b;
}
template <int D>
constexpr Mat<D> operator-(Mat<D> a) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] = -a.m[r][c];
  return a;
}
template <int D>
constexpr Mat<D> operator+(const Mat<D>& a) {
  return a;
}
template <int D>
constexpr Mat<D> operator*(Mat<D> a, double s) {
  return a *= s;
}
template <int D>
constexpr Mat<D> operator*(double s, Mat<D> a) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] = s * a.m[r][c];
  return a;
}
template <int D>
constexpr Mat<D> operator/(Mat<D> a, double s) {
  return a /= s;
}
template <int D>
constexpr Vec<D> operator*(const Mat<D>& a, const Vec<D>& v) {
  Vec<D> out{};
  for (int r = 0; r < D; ++r) {
    double s = a.m[r][0] * v.c[0];
    for (int c = 1; c < D; ++c) s += a.m[r][c] * v.c[c];
    out.c[r] = s;
  }
  return out;
}
template <int D>
constexpr Mat<D> operator*(const Mat<D>& a, const Mat<D>& b) {
  Mat<D> out{};
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) {
      double s = a.m[r][0] * b.m[0][c];
      for (int k = 1; k < D; ++k) s += a.m[r][k] * b.m[k][c];
      out.m[r][c] = s;
    }
  return out;
}
template <int D>
constexpr bool operator==(const Mat<D>& a, const Mat<D>& b) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
      if (!(a.m[r][c] == b.m[r][c])) return false;
  return true;
}
template <int D>
constexpr bool operator!=(const Mat<D>& a, const Mat<D>& b) {
  return !(a == b);
}

// ---- products and norms ---------------------------------------------------------------------
template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = a.c[0] * b.c[0];
  for (int k = 1; k < D; ++k) s += a.c[k] * b.c[k];
  return s;
}
constexpr Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return Vec<3>{{a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2],
                 a.c[0] * b.c[1] - a.c[1] * b.c[0]}};
}
/// The 2-D vector turned by +90 degrees: [-v.y, v.x].
constexpr Vec<2> perp(const Vec<2>& v) {
  return Vec<2>{{-v.c[1], v.c[0]}};
}
template <int D>
inline double norm(const Vec<D>& v) {
  return std::sqrt(dot(v, v));
}
/// v / |v|; the zero vector stays zero.
template <int D>
inline Vec<D> normalize(const Vec<D>& v) {
  const double n = norm(v);
  return n > 0.0 ? v / n : Vec<D>{};
}
template <int D>
constexpr Mat<D> outer(const Vec<D>& a, const Vec<D>& b) {
  Mat<D> out{};
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) out.m[r][c] = a.c[r] * b.c[c];
  return out;
}
/// dot() of a matrix: M v, v^T M (= M^T v) and the matrix product M N.
template <int D>
constexpr Vec<D> dot(const Mat<D>& a, const Vec<D>& v) {
  return a * v;
}
template <int D>
constexpr Vec<D> dot(const Vec<D>& v, const Mat<D>& a) {
  Vec<D> out{};
  for (int c = 0; c < D; ++c) {
    double s = v.c[0] * a.m[0][c];
    for (int k = 1; k < D; ++k) s += v.c[k] * a.m[k][c];
    out.c[c] = s;
  }
  return out;
}
template <int D>
constexpr Mat<D> dot(const Mat<D>& a, const Mat<D>& b) {
  return a * b;
}
/// outer() with a scalar scales the other argument (the tensor product with a scalar).
constexpr double outer(double a, double b) {
  return a * b;
}
template <int D>
constexpr Vec<D> outer(double s, const Vec<D>& v) {
  return s * v;
}
template <int D>
constexpr Vec<D> outer(const Vec<D>& v, double s) {
  return v * s;
}
template <int D>
constexpr Mat<D> outer(double s, const Mat<D>& a) {
  return s * a;
}
template <int D>
constexpr Mat<D> outer(const Mat<D>& a, double s) {
  return a * s;
}
constexpr double emul(double a, double b) {
  return a * b;
}
constexpr double ediv(double a, double b) {
  return a / b;
}
template <int D>
constexpr Vec<D> emul(Vec<D> a, const Vec<D>& b) {
  for (int k = 0; k < D; ++k) a.c[k] *= b.c[k];
  return a;
}
template <int D>
constexpr Vec<D> ediv(Vec<D> a, const Vec<D>& b) {
  for (int k = 0; k < D; ++k) a.c[k] /= b.c[k];
  return a;
}
template <int D>
constexpr Mat<D> emul(Mat<D> a, const Mat<D>& b) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] *= b.m[r][c];
  return a;
}
template <int D>
constexpr Mat<D> ediv(Mat<D> a, const Mat<D>& b) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.m[r][c] /= b.m[r][c];
  return a;
}

// ---- matrix functions -----------------------------------------------------------------------
template <int D>
constexpr Mat<D> transpose(const Mat<D>& a) {
  Mat<D> out{};
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) out.m[c][r] = a.m[r][c];
  return out;
}
template <int D>
constexpr double trace(const Mat<D>& a) {
  double s = a.m[0][0];
  for (int k = 1; k < D; ++k) s += a.m[k][k];
  return s;
}
template <int D>
constexpr double det(const Mat<D>& a) {
  if constexpr (D == 1) {
    return a.m[0][0];
  } else if constexpr (D == 2) {
    return a.m[0][0] * a.m[1][1] - a.m[0][1] * a.m[1][0];
  } else {
    return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
           a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
           a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
  }
}
/// The inverse by the adjugate; a singular matrix gives Inf/NaN entries (caught by the NaN check).
template <int D>
constexpr Mat<D> inverse(const Mat<D>& a) {
  Mat<D> out{};
  if constexpr (D == 1) {
    out.m[0][0] = 1.0 / a.m[0][0];
  } else if constexpr (D == 2) {
    const double d = det(a);
    out.m[0][0] = a.m[1][1] / d;
    out.m[0][1] = -a.m[0][1] / d;
    out.m[1][0] = -a.m[1][0] / d;
    out.m[1][1] = a.m[0][0] / d;
  } else {
    const double d = det(a);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        // cofactor of (c, r): rows/columns other than c/r, cyclic order gives the sign.
        const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
        out.m[r][c] = (a.m[r1][c1] * a.m[r2][c2] - a.m[r1][c2] * a.m[r2][c1]) / d;
      }
  }
  return out;
}

}  // namespace nrt
