#pragma once
/// The distance test of the pair-list build (nrt/pair_list.hpp) for up to eight consecutive
/// candidates at once, with AVX-512 (generated code is built with -march=native).
///
/// Needs: positions as nrt::Vec<D> (D doubles each, no padding), candidates j .. j + count - 1
/// (count <= 8) in one cell's contiguous range.
/// Guarantees: keep8 returns the bit mask of the candidates the scalar test keeps
/// (|r_j - r_i|^2 < reach2, and j != i unless `self`), computing |d|^2 as norm2 does (x²
/// first, then + y², + z², each a fused multiply-add);
/// store8 writes the kept indices, in order, to out[0, popcount). Without AVX-512, or for
/// another position type, `enabled<V>` is false and the build stays scalar.
#include <cmath>
#include <type_traits>

#include "nrt/tensor.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define NRT_PAIR_LIST_SIMD 1
#endif

namespace nrt::list_simd {

#ifdef NRT_PAIR_LIST_SIMD
template <class V>
inline constexpr bool enabled =
    std::is_same_v<V, Vec<1>> || std::is_same_v<V, Vec<2>> || std::is_same_v<V, Vec<3>>;

/// The load mask of the `t` doubles from a block's start that belong to it (all 8 if t >= 8).
inline __mmask8 first(int t) {
  return static_cast<__mmask8>(t >= 8 ? 0xffu : t <= 0 ? 0u : (1u << t) - 1u);
}

/// |d|^2 of the `count` (1..8) candidates j .. j + count - 1 (their coordinates de-interleaved
/// from the array of Vec<D>; nothing past them is read). Lanes from `count` on are garbage.
template <int D>
inline __m512d distance2_8(const Vec<D>* r, int j, int count, const Vec<D>& ri) {
  static_assert(sizeof(Vec<D>) == D * sizeof(double), "Vec<D> is D packed doubles");
  const double* p = r[j].c;
  const int t = D * count;  // doubles in the block
  const __m512d a0 = _mm512_maskz_loadu_pd(first(t), p);
  if constexpr (D == 1) {
    const __m512d dx = _mm512_sub_pd(a0, _mm512_set1_pd(ri.c[0]));
    return _mm512_mul_pd(dx, dx);
  } else if constexpr (D == 2) {
    const __m512d a1 = _mm512_maskz_loadu_pd(first(t - 8), p + 8);
    const __m512d x = _mm512_permutex2var_pd(a0, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), a1);
    const __m512d y = _mm512_permutex2var_pd(a0, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), a1);
    const __m512d dx = _mm512_sub_pd(x, _mm512_set1_pd(ri.c[0]));
    const __m512d dy = _mm512_sub_pd(y, _mm512_set1_pd(ri.c[1]));
    return _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
  } else {
    const __m512d a1 = _mm512_maskz_loadu_pd(first(t - 8), p + 8);
    const __m512d a2 = _mm512_maskz_loadu_pd(first(t - 16), p + 16);
    // a0 = x0 y0 z0 x1 y1 z1 x2 y2 | a1 = z2 x3 y3 z3 x4 y4 z4 x5 | a2 = y5 z5 x6 y6 z6 x7 y7 z7
    const __m512d tx = _mm512_permutex2var_pd(a0, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), a1);
    const __m512d ty = _mm512_permutex2var_pd(a0, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), a1);
    const __m512d tz = _mm512_permutex2var_pd(a0, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), a1);
    const __m512d x = _mm512_permutex2var_pd(tx, _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), a2);
    const __m512d y = _mm512_permutex2var_pd(ty, _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), a2);
    const __m512d z = _mm512_permutex2var_pd(tz, _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), a2);
    const __m512d dx = _mm512_sub_pd(x, _mm512_set1_pd(ri.c[0]));
    const __m512d dy = _mm512_sub_pd(y, _mm512_set1_pd(ri.c[1]));
    const __m512d dz = _mm512_sub_pd(z, _mm512_set1_pd(ri.c[2]));
    return _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
  }
}

/// The mask of the kept candidates among j .. j + count - 1 (bit k: candidate j + k; count
/// 1..8, bits from count on clear).
template <int D>
inline unsigned keep8(const Vec<D>* r, int j, const Vec<D>& ri, double reach2, bool self, int i,
                      int count = 8) {
  const __mmask8 near =
      _mm512_cmp_pd_mask(distance2_8<D>(r, j, count, ri), _mm512_set1_pd(reach2), _CMP_LT_OQ);
  const unsigned not_i = self || i < j || i >= j + 8 ? 0xffu : ~(1u << (i - j)) & 0xffu;
  return static_cast<unsigned>(near) & not_i & static_cast<unsigned>(first(count));
}

/// Writes the indices j + k of the set bits k of `mask`, in order, to out[0, popcount(mask)).
inline void store8(int* out, unsigned mask, int j) {
  const __m256i idx =
      _mm256_add_epi32(_mm256_set1_epi32(j), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  _mm256_mask_compressstoreu_epi32(out, static_cast<__mmask8>(mask), idx);
}
#else
template <class V>
inline constexpr bool enabled = false;
#endif

/// |d|^2 as the build's scalar test computes it: where the vector test exists, in its order
/// (fused: the two agree on every candidate, tested); otherwise as nrt::dot.
template <class V>
inline double norm2(const V& d) {
  if constexpr (enabled<V>) {
    double s = d.c[0] * d.c[0];
    for (std::size_t k = 1; k < sizeof(V) / sizeof(double); ++k) s = std::fma(d.c[k], d.c[k], s);
    return s;
  } else {
    return dot(d, d);
  }
}

}  // namespace nrt::list_simd
