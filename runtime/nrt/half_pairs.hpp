#pragma once
/// All-pairs passes that visit each unordered pair once (Newton's third law), for sums whose
/// term is symmetric or antisymmetric in i and j (the compiler proves it:
/// nautc/lower/symmetry.hpp): the term e(i, j) goes to i, and +e or -e to j.
///
///   - nrt::HalfSum<T>: a pair sum of type T at every particle, one zeroed array per component
///     (8 consecutive j are one vector load, add and store).
///   - nrt::half_pairs(n, row): calls row(i, jb, je) so that every pair {i, j}, i != j, is in
///     exactly one call's range [jb, je). The particles are cut into T tiles (T even, fixed by n
///     alone: half_tiles); the tile pairs (a, b) run in the T - 1 rounds of a round-robin
///     tournament (T/2 disjoint pairs per round: i in tile a, j in tile b), then one round of the
///     diagonal tiles (i in tile a, i < j in tile a). The pairs of a round go to the threads
///     (`omp for`, a barrier between rounds): no two calls running at once touch the same
///     particle, and every particle receives its contributions in an order fixed by n. The
///     result is therefore the same bits on any thread count and on any run (restart =
///     uninterrupted), also when n <= parallel_min_pair runs it serially.
///   - nrt::for_each_in(jb, je, pair): pair(j, lane, Q) for j in [jb, je), in blocks of
///     pair_lanes as nrt::for_each_other does (two calls per block for the Q.qpow starts,
///     nrt/rsqrt.hpp). Q.add(lanes, t) adds t into the lane of i's partial sums (add them to the
///     HalfSum with H.add(i, lane_total)); Q.add_at(H, j, t) and Q.sub_at(H, j, t) give ±t to j.
/// Needs: row callables that write only entries i (at the end of the row) and j in their
/// range, and read nothing the pass writes.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "nrt/pairs.hpp"
#include "nrt/parallel.hpp"

namespace nrt {

template <class T>
class HalfSum {
 public:
  static constexpr int components = tensor_size(T{});
  explicit HalfSum(int n) {
    for (int k = 0; k < components; ++k) {
      data_[k].assign(static_cast<std::size_t>(n) + 8, 0.0);
      double* p = data_[k].data();
      p += (64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64 / sizeof(double);
      p_[k] = p;
    }
  }
  HalfSum(const HalfSum&) = delete;
  HalfSum& operator=(const HalfSum&) = delete;

  double* component_array(int k) const { return p_[k]; }
  /// The sum at i.
  T at(int i) const {
    T out{};
    auto* o = const_cast<double*>(tensor_data(out));
    for (int k = 0; k < components; ++k) o[k] = p_[k][i];
    return out;
  }
  void add(int i, const T& t) {
    for (int k = 0; k < components; ++k) p_[k][i] += component(t, k);
  }

 private:
  std::vector<double> data_[components];
  double* p_[components] = {};
};

/// pair(j, lane, Q) for every j in [jb, je), in blocks of pair_lanes (see above).
template <class F, int L = pair_lanes>
__attribute__((always_inline)) inline void for_each_in(int jb, int je, F&& pair) {
  static_assert(L == rsqrt_lanes, "rsqrt_start computes pair_lanes starts");
  int j0 = jb;
  for (; j0 + L <= je; j0 += L) detail::lane_block<L, true>(j0, L, pair);
  if (j0 < je) detail::lane_block<L, false>(j0, je - j0, pair);
}

/// The tiles of a half pass: `count` (even, >= 2) tiles of `size` particles (a multiple of 8;
/// the last ones may be short or empty). A function of n only.
struct HalfTiles {
  int n = 0, count = 2, size = 8;
  int begin(int t) const { return std::min(n, t * size); }
  int end(int t) const { return std::min(n, (t + 1) * size); }
};

inline HalfTiles half_tiles(int n) {
  constexpr int target = 512;  // a tile's positions and sums stay in the L1 cache
  HalfTiles t;
  t.n = n;
  t.count = std::max(2, (n + target - 1) / target);
  t.count += t.count % 2;
  t.size = std::max(8, ((n + t.count - 1) / t.count + 7) / 8 * 8);
  return t;
}

/// The k-th tile pair of round r of the round-robin (circle) schedule of `count` tiles:
/// every pair a != b once over the count - 1 rounds, each tile once per round.
inline void round_pair(int count, int r, int k, int& a, int& b) {
  const int m = count - 1;
  if (k == 0) {
    a = r;
    b = m;
  } else {
    a = (r + k) % m;
    b = (r - k + m) % m;
  }
}

template <class F>
void half_pairs(int n, F&& row) {
  const HalfTiles t = half_tiles(n);
  const int rounds = t.count - 1, per_round = t.count / 2;
  parallel_run(n > parallel_min_pair, [&] {
    for (int r = 0; r < rounds; ++r) {
#pragma omp for schedule(dynamic, 1)
      for (int k = 0; k < per_round; ++k) {
        int a = 0, b = 0;
        round_pair(t.count, r, k, a, b);
        if (t.begin(b) < t.end(b))
          for (int i = t.begin(a), e = t.end(a); i < e; ++i) row(i, t.begin(b), t.end(b));
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (int a = 0; a < t.count; ++a)
      for (int i = t.begin(a), e = t.end(a); i + 1 < e; ++i) row(i, i + 1, e);
  });
}

}  // namespace nrt
