#pragma once
/// What generated all-pairs passes (`within all`) use to vectorise their inner loop without
/// making the result depend on anything but i and n:
///   - nrt::Lanes<T>: L partial sums of a pair sum, one per lane; a pair j adds into lane
///     (j - first) mod L of its half (see for_each_other), and total() combines the lanes in a
///     fixed tree order. The summation order is therefore a function of (i, n) only: the same
///     on any thread count, on any run, at any array alignment (unlike `omp simd reduction`,
///     whose peeling for alignment would make it depend on addresses).
///   - nrt::SoaPositions<D>: the positions copied to one array per axis (unit-stride loads),
///     each starting on a 64-byte boundary.
///   - nrt::for_each_other(i, n, pair): calls pair(j, lane) for every j != i in [0, n): j < i,
///     then j > i, each half in blocks of L consecutive j (lane = offset in the block, the
///     block loop under `omp simd`), its remainder into lanes 0, 1, ...
///     A pair callable of (j, lane, Q) is called twice per block instead (see LaneCollect):
///     once to record the arguments of its Q.qpow(x, q) calls (x^-0.5, x^-1.5, ...), whose
///     starts 1/√x are then computed for the whole block at once (nrt/rsqrt.hpp: vrsqrt14pd with
///     AVX-512), and once to compute the pair with them and add it (Q.add).
/// Needs: a pair callable that only reads shared data and adds into Lanes at its lane (or,
/// with Q, through Q.add only, and whose Q.qpow calls happen in the same order on both calls).
#include <cstdint>
#include <type_traits>
#include <vector>

#include "nrt/check.hpp"
#include "nrt/kernels.hpp"
#include "nrt/rsqrt.hpp"
#include "nrt/tensor.hpp"

namespace nrt {

inline constexpr int pair_lanes = 8;  // lane_total is written for 8

__attribute__((always_inline)) inline double component(double x, int) {
  return x;
}
template <int D>
inline double component(const Vec<D>& v, int k) {
  return v[k];
}
template <int D>
inline double component(const Mat<D>& m, int k) {
  return m.m[k / D][k % D];
}

/// The lane array of a pair sum of type T: components x lanes doubles.
template <class T>
using Lanes = double[tensor_size(T{})][pair_lanes];

template <class T, int C, int L>
__attribute__((always_inline)) inline void lane_add(double (&acc)[C][L], int lane, const T& t) {
  for (int k = 0; k < C; ++k) acc[k][lane] += component(t, k);
}

/// The lanes summed pairwise: ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)). Written with constant
/// indices only, so that the compiler keeps the lanes in registers through the pair loop.
template <class T, int C>
inline T lane_total(const double (&acc)[C][8]) {
  T out{};
  auto* o = const_cast<double*>(tensor_data(out));
  for (int k = 0; k < C; ++k) {
    const double* a = acc[k];
    o[k] = ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
  return out;
}

template <int D>
class SoaPositions {
 public:
  /// Each axis starts on a 64-byte boundary: a block of 8 lanes is one aligned cache line.
  SoaPositions(const Vec<D>* r, int n) {
    for (int a = 0; a < D; ++a) {
      x_[a].resize(static_cast<std::size_t>(n) + 8);
      double* p = x_[a].data();
      p += (64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64 / sizeof(double);
      for (int k = 0; k < n; ++k) p[k] = r[k][a];
      p_[a] = p;
    }
  }
  const double* at_ptr(int a) const { return p_[a]; }
  Vec<D> at(int j) const {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = p_[a][j];
    return v;
  }

 private:
  std::vector<double> x_[D];
  const double* p_[D] = {};
};

/// The arguments and starts of the Q.qpow calls of one block of lanes, in call order
/// (the calls after the first `slots` use nrt::qpow).
struct RsqrtBlock {
  static constexpr int slots = 4;
  alignas(64) double x[slots][pair_lanes];
  alignas(64) double y[slots][pair_lanes];
};

/// True for the exponents rsqrt_pow takes: q/4 = -0.5, -1.5, -2.5, ...
constexpr bool rsqrt_exponent(int q) {
  return q < 0 && (-q) % 4 == 2;
}

/// The first call of a pair in a block: records the argument of each Q.qpow and adds nothing
/// (the compiler drops what only the sums would have used).
class LaneCollect {
 public:
  LaneCollect(RsqrtBlock& b, int lane) : b_(b), l_(lane) {}
  __attribute__((always_inline)) double qpow(double x, int q) {
    if (rsqrt_exponent(q) && k_ < RsqrtBlock::slots) b_.x[k_++][l_] = x;
    return nrt::qpow(x, q);  // its value only matters to a later argument (then it is close)
  }
  template <class A, class T>
  void add(A&, const T&) {}
  template <class H, class T>
  void add_at(H&, int, const T&) {}
  template <class H, class T>
  void sub_at(H&, int, const T&) {}

 private:
  RsqrtBlock& b_;
  int l_;
  int k_ = 0;
};

/// The second call: each Q.qpow refines its start (nrt::rsqrt_pow); Q.add adds into the lane;
/// in a half pass (nrt/half_pairs.hpp) Q.add_at / Q.sub_at give +t / -t to j's entry of a HalfSum.
class LaneUse {
 public:
  LaneUse(const RsqrtBlock& b, int lane) : b_(b), l_(lane) {}
  __attribute__((always_inline)) double qpow(double x, int q) {
    if (rsqrt_exponent(q) && k_ < RsqrtBlock::slots) return rsqrt_pow(x, b_.y[k_++][l_], q);
    return nrt::qpow(x, q);
  }
  template <class A, class T>
  __attribute__((always_inline)) void add(A& acc, const T& t) {
    lane_add(acc, l_, t);
  }
  template <class H, class T>
  __attribute__((always_inline)) void add_at(H& h, int j, const T& t) {
    for (int k = 0; k < H::components; ++k) h.component_array(k)[j] += component(t, k);
  }
  template <class H, class T>
  __attribute__((always_inline)) void sub_at(H& h, int j, const T& t) {
    for (int k = 0; k < H::components; ++k) h.component_array(k)[j] -= component(t, k);
  }

 private:
  const RsqrtBlock& b_;
  int l_;
  int k_ = 0;
};

namespace detail {

/// pair(j0 + l, l, q) with a Q q(b, l) per lane l: every lane of a full block under `omp simd`,
/// else the first m.
template <class Q, int L, bool Full, class F>
__attribute__((always_inline)) inline void lane_calls(RsqrtBlock& b, int j0, int m, F& pair) {
  if constexpr (Full) {
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      Q q(b, l);
      pair(j0 + l, l, q);
    }
  } else {
    for (int l = 0; l < m; ++l) {
      Q q(b, l);
      pair(j0 + l, l, q);
    }
  }
}

/// One block [j0, j0 + m) of lanes 0..m-1 for a pair callable of (j, lane, Q): the LaneCollect
/// call gathers the x of its x^-(k+1/2), the LaneUse call computes with their rsqrt starts;
/// unused lanes and slots start from 1.0.
template <int L, bool Full, class F>
__attribute__((always_inline)) inline void lane_block(int j0, int m, F& pair) {
  RsqrtBlock b;
  for (int k = 0; k < RsqrtBlock::slots; ++k)
    for (int l = 0; l < L; ++l) b.x[k][l] = 1.0;
  lane_calls<LaneCollect, L, Full>(b, j0, m, pair);
  for (int k = 0; k < RsqrtBlock::slots; ++k) rsqrt_start(b.x[k], b.y[k]);
  lane_calls<LaneUse, L, Full>(b, j0, m, pair);
}

}  // namespace detail

template <class F, int L = pair_lanes>
inline void for_each_other(int i, int n, F&& pair) {
  static_assert(L == rsqrt_lanes, "rsqrt_start computes pair_lanes starts");
  for (int half = 0; half < 2; ++half) {
    const int begin = half ? i + 1 : 0, end = half ? n : i;
    int j0 = begin;
    if constexpr (std::is_invocable_v<F&, int, int>) {
      for (; j0 + L <= end; j0 += L) {
#pragma omp simd
        for (int l = 0; l < L; ++l) pair(j0 + l, l);
      }
      for (int l = 0; j0 + l < end; ++l) pair(j0 + l, l);
    } else {
      for (; j0 + L <= end; j0 += L) detail::lane_block<L, true>(j0, L, pair);
      if (j0 < end) detail::lane_block<L, false>(j0, end - j0, pair);
    }
  }
}

}  // namespace nrt
