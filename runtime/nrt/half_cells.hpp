#pragma once
/// Neighbour passes that visit each pair of real particles once (Newton's third law), for sums
/// whose term is symmetric or antisymmetric in i and j (the compiler proves it:
/// nautc/lower/symmetry.hpp): the term e(i, j) goes to i, and +e or -e to j.
///
///   - The pass reads a pair list (nrt::PairList) and takes only its entries j > i: a list built
///     with `half` holds nothing else; a full one (another pass of the step needs every j)
///     is read with the entries j <= i skipped. A ghost j (j >= n: a periodic image or a
///     mirror) gives its term to i only; the real particle it stands for meets the ghost of i
///     in its own row.
///   - nrt::half_cells(L, n, row): calls row(i) once for every i in [0, n). The particles are
///     cut into blocks of HalfBlocks::size consecutive indices, so that row(i) of block k
///     writes only blocks k to k + C - 1 (C colours, size > half_span() / (C - 1)). The blocks
///     of colour 0 (k % C == 0) run first (nrt::Chunks), then, after a barrier, those of colour
///     1, and so on: no two rows running at once touch the same particle, and every particle
///     receives its terms in an order fixed by the list alone. The result is therefore the same
///     bits on any thread count and across a restart (the list is a function of the array order, r,
///     ref and n: nrt/verlet.hpp), also when n <= parallel_min_cells runs it serially.
///   - nrt::zero_sums(v, n): the sum array of a pass, its first n entries zeroed (grown to n if
///     shorter; a field's array, which also holds the ghosts, keeps its size).
/// Needs: rows that write only entries i and real j of i's list, and read nothing the pass
/// writes.
#include <algorithm>
#include <vector>

#include "nrt/pair_list.hpp"
#include "nrt/parallel.hpp"

namespace nrt {

/// The blocks of a half pass: `count` blocks of `size` consecutive particles (the last short),
/// in `colours` phases (block k in phase k % colours). A row of block k writes blocks k to
/// k + colours - 1 only, so the blocks of one phase write disjoint particles.
struct HalfBlocks {
  static constexpr int max_colours = 8;
  int n = 0, size = 1, count = 0, colours = 2;
  int begin(int b) const { return std::min(n, b * size); }
  int end(int b) const { return std::min(n, (b + 1) * size); }
  /// Blocks in phase c.
  int in_phase(int c) const { return c < count ? (count - c + colours - 1) / colours : 0; }
};

/// Blocks of more than half_span() / (colours - 1) particles (at least 32), with the fewest
/// colours (2 ... 8) that give every phase 8 blocks or more, so that two threads sharing a
/// phase's blocks stay balanced. A function of the list and n (not of the thread count).
inline HalfBlocks half_blocks(const PairList& L, int n) {
  HalfBlocks b;
  b.n = n;
  const int span = L.half_span();
  for (int c = 2; c <= HalfBlocks::max_colours; ++c) {
    b.colours = c;
    b.size = std::max(32, span / (c - 1) + 1);
    b.count = n > 0 ? (n + b.size - 1) / b.size : 0;
    if (b.in_phase(c - 1) >= 8 || b.size == 32) break;
  }
  return b;
}

template <class F>
void half_cells(const PairList& L, int n, F&& row) {
  const HalfBlocks b = half_blocks(L, n);
  // Each phase's blocks through nrt::Chunks: a thread first takes those of its own static
  // block of particles (whose sums and state the per-particle loops after the pass then find
  // in its own cache: with schedule(dynamic) the DEM bed's integrator took 2x as long on two
  // threads), then helps with the others'.
  Chunks phase[HalfBlocks::max_colours];
  for (int c = 0; c < b.colours; ++c) phase[c].reset(b.in_phase(c), 1);
  // fewer than two blocks per colour: the phases cannot keep two threads busy
  parallel_run(n > parallel_min_cells && b.count >= 2 * b.colours, [&] {
    for (int c = 0; c < b.colours; ++c) {
      if (c > 0) {
#pragma omp barrier
      }
      phase[c].run([&](const int kb, const int ke) {
        for (int k = kb; k < ke; ++k) {
          const int block = c + k * b.colours;
          for (int i = b.begin(block), e = b.end(block); i < e; ++i) row(i);
        }
      });
    }
  });
}

template <class T>
void zero_sums(std::vector<T>& v, int n) {
  if (v.size() < static_cast<std::size_t>(n)) v.resize(static_cast<std::size_t>(n));
  T* p = v.data();
  parallel_run(n > parallel_min, [&] {
#pragma omp for schedule(static) nowait
    for (int i = 0; i < n; ++i) p[i] = T{};
  });
}

}  // namespace nrt
