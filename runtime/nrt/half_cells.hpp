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
///     cut into blocks of HalfBlocks::size consecutive indices, more than the list's
///     half_span(), so that row(i) of a block writes only the block and the next one. The even
///     blocks run first (nrt::Chunks), then, after a barrier, the odd ones: no two rows
///     running at once touch the same particle, and every particle receives its terms in an
///     order fixed by the list alone. The result is therefore the same bits on any thread
///     count and across a restart (the list is a function of the array order, r, ref and n:
///     nrt/verlet.hpp), also when n <= parallel_min_cells runs it serially.
///   - nrt::zero_sums(v, n): the sum array of a pass, n zeros (its capacity kept across steps).
/// Needs: rows that write only entries i and real j of i's list, and read nothing the pass
/// writes.
#include <algorithm>
#include <vector>

#include "nrt/pair_list.hpp"
#include "nrt/parallel.hpp"

namespace nrt {

/// The blocks of a half pass: `count` blocks of `size` consecutive particles (the last short).
struct HalfBlocks {
  int n = 0, size = 1, count = 0;
  int begin(int b) const { return std::min(n, b * size); }
  int end(int b) const { return std::min(n, (b + 1) * size); }
};

/// Blocks longer than the list's half span (so a row writes its own block and the next one
/// only), and at least 64 particles. A function of the list and n.
inline HalfBlocks half_blocks(const PairList& L, int n) {
  HalfBlocks b;
  b.n = n;
  b.size = std::max(64, L.half_span() + 1);
  b.count = n > 0 ? (n + b.size - 1) / b.size : 0;
  return b;
}

template <class F>
void half_cells(const PairList& L, int n, F&& row) {
  const HalfBlocks b = half_blocks(L, n);
  // Each phase's blocks through nrt::Chunks: a thread first takes those of its own static
  // block of particles (whose sums and state the per-particle loops after the pass then find
  // in its own cache: with schedule(dynamic) the DEM bed's integrator took 2x as long on two
  // threads), then helps with the others'.
  Chunks even((b.count + 1) / 2, 1), odd(b.count / 2, 1);
  // fewer than four blocks: the two phases cannot keep two threads busy
  parallel_run(n > parallel_min_cells && b.count >= 4, [&] {
    even.run([&](const int kb, const int ke) {
      for (int k = kb; k < ke; ++k)
        for (int i = b.begin(2 * k), e = b.end(2 * k); i < e; ++i) row(i);
    });
#pragma omp barrier
    odd.run([&](const int kb, const int ke) {
      for (int k = kb; k < ke; ++k)
        for (int i = b.begin(2 * k + 1), e = b.end(2 * k + 1); i < e; ++i) row(i);
    });
  });
}

template <class T>
void zero_sums(std::vector<T>& v, int n) {
  v.resize(static_cast<std::size_t>(n));
  T* p = v.data();
  parallel_run(n > parallel_min, [&] {
#pragma omp for schedule(static) nowait
    for (int i = 0; i < n; ++i) p[i] = T{};
  });
}

}  // namespace nrt
