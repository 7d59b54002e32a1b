#pragma once
/// nrt::PairList: the candidates of every real particle, taken once from a cell list and then
/// read by every pair pass that runs before the positions change again (generated code builds
/// it before the first neighbour pass of such a group, see nautc/codegen/step.cpp).
///
/// Needs: a neighbour structure NB with the accessors of the generated cell loop (cell_of,
/// stencil_size, stencil, cell_begin, cell_end: nrt::Neighbours<D>, nrt::mpi::Halo<D>) and the
/// positions of its real and ghost entries.
/// Guarantees: after build(nb, r, n, reach2, self), the entries [begin(i), end(i)) of particle i
/// are exactly the j of the cell loop of i with |r_j - r_i|^2 < reach2 (j == i included only
/// with `self`: generated code passes false when no pass sums `including self`), in the cell
/// loop's order (stencil offset, then index in the cell). A pass that reads them with its
/// own reach test (reach <= the list's) therefore sums the same terms in the same order as the
/// cell loop: results are bit-identical to scanning the cells.
/// Storage: build() packs the entries (compressed rows: 32-bit indices, one 32-bit offset per
/// particle, the entry array sized to the count with 1/16 headroom, never doubled); a pass that
/// records its candidates as it scans the cells (start / slots_of / set_count / complete) uses
/// a fixed number of slots per particle, grown (and the list rebuilt) when a particle has more.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "nrt/pair_list_simd.hpp"
#include "nrt/parallel.hpp"
#include "nrt/tensor.hpp"

namespace nrt {

class PairList {
 public:
  /// Packs the candidates of every particle. One pass when the previous build had the same n
  /// (a Verlet rebuild): each chunk of particles writes into a region sized from its previous
  /// count (+1/16; +1/8 after an overflow), and the regions are then moved together;
  /// otherwise, or when a region overflows, a counting pass sets the offsets and a second pass
  /// fills them. The entries are the same either way.
  /// `half`: only the candidates j > i (each pair of real particles once, and every ghost:
  /// nrt/half_cells.hpp); j == i is then never an entry.
  template <class NB, class V>
  void build(const NB& nb, const V* r, int n, double reach2, bool self = true, bool half = false) {
    const bool again = packed_ && n_ == n && !begin_.empty() && half_ == half;
    self_ = self && !half;
    half_ = half;
    span_ = -1;
    n_ = n;
    packed_ = true;
    std::vector<int>().swap(count_);  // only the recording layout uses it
    passes_ = 1;
    if (again && build_in_chunks(nb, r, n, reach2)) return;
    passes_ = 2;
    build_counted(nb, r, n, reach2);
  }
  // ---- a pass that scans the cells itself records its candidates as it goes ----
  /// Room for n particles at the current slot count (the entries are then written through
  /// slots_of / set_count, with the same branch-free cursor as `fill`).
  void start(int n) {
    n_ = n;
    span_ = -1;  // the recording layout holds every candidate (never a half list)
    half_ = false;
    if (slots_ < 8) slots_ = 8;
    resize_exact(count_, static_cast<std::size_t>(n), 0);
    resize_exact(begin_, static_cast<std::size_t>(n) + 1, 0);
    resize_exact(index_, static_cast<std::size_t>(n) * static_cast<std::size_t>(slots_), 0);
    for (int i = 0; i <= n; ++i) begin_[i] = i * slots_;
    packed_ = false;
  }
  int* slots_of(int i) { return index_.data() + static_cast<std::size_t>(i) * slots_; }
  void set_count(int i, int c) { count_[i] = i * slots_ + c; }
  /// True when every particle's candidates fit; otherwise the slot count is raised (the caller
  /// then calls build(), which records them again).
  bool complete() {
    if (packed_) return true;  // packed by build()
    int most = 0;
    for (int i = 0; i < n_; ++i) most = std::max(most, count(i));
    if (most < slots_) return true;
    slots_ = (most + 8) / 8 * 8 + 8;
    return false;
  }

  int begin(int i) const { return begin_[i]; }
  int end(int i) const { return packed_ ? begin_[i + 1] : count_[i]; }
  int at(int k) const { return index_[k]; }
  /// Slots per particle of the recording layout (start / slots_of).
  int slots() const { return slots_; }
  int count(int i) const { return end(i) - begin_[i]; }
  int size() const { return n_; }
  /// Whether the list holds only j > i (build's `half`).
  bool half() const { return half_; }
  /// The largest j - i over the entries j of every i with i < j < n (real partners after i;
  /// 0 when there are none), computed on the first call after a build. Half passes
  /// (nrt/half_cells.hpp) cut the particles into blocks of more than this many.
  int half_span() const {
    if (span_ >= 0) return span_;
    const int n = n_;
    int span = 0;
    for (int i = 0; i < n; ++i)  // serial: O(entries), once per build
      for (int k = begin(i), e = end(i); k < e; ++k) {
        const int j = index_[k];
        span = std::max(span, j < n ? j - i : 0);
      }
    span_ = span;
    return span;
  }
  /// Passes over the cells the last build() took: 1 (one-pass) or 2 (counted; for tests).
  int passes() const { return passes_; }
  /// Bytes held (the entries' capacity, the offsets and the recording counts).
  std::size_t bytes() const {
    return (index_.capacity() + begin_.capacity() + count_.capacity()) * sizeof(int);
  }

 private:
  static constexpr int chunk = 512;  ///< particles per region of the one-pass build

  /// The two-pass build: counts, offsets, then the entries at their offsets.
  template <class NB, class V>
  void build_counted(const NB& nb, const V* r, int n, double reach2) {
    resize_exact(begin_, static_cast<std::size_t>(n) + 1, 0);
    int* off = begin_.data();
    off[0] = 0;
    parallel_run(n > parallel_min_cells, [&] {
#pragma omp for schedule(static) nowait
      for (int i = 0; i < n; ++i) off[i + 1] = count_within(nb, r, i, reach2, self_, from(i));
    });
    for (int i = 0; i < n; ++i) off[i + 1] += off[i];
    const std::size_t total = static_cast<std::size_t>(off[n]);
    resize_exact(index_, total, total / 16);
    int* idx = index_.data();
    parallel_run(n > parallel_min_cells, [&] {
#pragma omp for schedule(static) nowait
      for (int i = 0; i < n; ++i)
        fill_packed(nb, r, i, reach2, self_, from(i), idx + off[i], off[i + 1] - off[i]);
    });
  }

  /// The one-pass build over chunks of `chunk` particles, each writing from a start sized by the
  /// previous offsets (begin_, same n). False (nothing usable) when some region overflowed.
  template <class NB, class V>
  bool build_in_chunks(const NB& nb, const V* r, int n, double reach2) {
    const int chunks = (n + chunk - 1) / chunk;
    std::vector<std::size_t> start(static_cast<std::size_t>(chunks) + 1, 0);
    for (int t = 0; t < chunks; ++t) {
      const int a = t * chunk, b = std::min(n, a + chunk);
      const std::size_t before = static_cast<std::size_t>(begin_[b] - begin_[a]);
      start[t + 1] = start[t] + before + (before >> slack_shift_) + 16;
    }
    if (start[chunks] > static_cast<std::size_t>(INT32_MAX)) return false;
    resize_exact(index_, start[chunks], 0);
    int* idx = index_.data();
    int* cnt = begin_.data() + 1;  // counts first, offsets after the pass
    // The regions in nrt::Chunks: each thread first builds its own static block's (the
    // particles it then takes first in the pair passes), then helps with the others' (a
    // denser half of the domain no longer holds up the build).
    Chunks work(chunks, 1);
    const unsigned overflow = parallel_or(n > parallel_min_cells, [&](unsigned& over) {
      work.run([&](const int t_begin, const int t_end) {
        for (int t = t_begin; t < t_end; ++t) {
          const int a = t * chunk, b = std::min(n, a + chunk);
          int* out = idx + start[t];
          const int room = static_cast<int>(start[t + 1] - start[t]);
          int used = 0;
          for (int i = a; i < b; ++i) {
            const int c = fill_bounded(nb, r, i, reach2, self_, from(i), out + used, room - used);
            cnt[i] = c;
            used += c;
            if (used > room) {
              over = 1u;
              break;
            }
          }
        }
      });
    });
    if (overflow != 0u) {
      if (slack_shift_ > 3) --slack_shift_;  // more room next time: 1/8 instead of 1/16
      return false;
    }
    begin_[0] = 0;
    for (int i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
    for (int t = 0; t < chunks; ++t) {  // regions moved down to their offsets, in order
      const int a = t * chunk, b = std::min(n, a + chunk);
      const std::size_t to = static_cast<std::size_t>(begin_[a]);
      const std::size_t count = static_cast<std::size_t>(begin_[b] - begin_[a]);
      if (to != start[t] && count > 0) std::memmove(idx + to, idx + start[t], count * sizeof(int));
    }
    index_.resize(static_cast<std::size_t>(begin_[n]));
    return true;
  }

  /// The first index a candidate of i may have: i + 1 for a half list, else 0.
  int from(int i) const {
    return half_ ? i + 1 : 0;
  }

  /// The candidates of i written into out[0, room) (scan_cell, cell by cell). Returns their
  /// number (> room: overflowed).
  template <class NB, class V>
  static int fill_bounded(const NB& nb, const V* r, int i, double reach2, bool self, int lo,
                          int* out, int room) {
    const V ri = r[i];
    int c = 0;
    for_each_range(nb, i, lo, [&](int j, int e) {
      c = scan_cell(r, ri, i, reach2, self, j, e, out, c, room);
      return true;
    });
    return c;
  }

  /// f(j, e) for the index ranges of i's stencil cells in the stencil's order, from index lo on:
  /// the three cells of a row along x as one range when their entries are consecutive (no ghost
  /// cell between them), so a sparse grid (a sphere or two per cell) costs 9 scans, not 27, with
  /// the same entries in the same order. Stops when f returns false.
  template <class NB, class F>
  static void for_each_range(const NB& nb, int i, int lo, F&& f) {
    const int ci = nb.cell_of(i), size = nb.stencil_size();
    const bool rows = size % 3 == 0 && nb.stencil(1) == nb.stencil(0) + 1 &&
                      nb.stencil(2) == nb.stencil(0) + 2;  // x-stride 1 (the cell order)
    for (int o = 0; o < size;) {
      const int cell = ci + nb.stencil(o);
      if (rows) {
        const int b0 = nb.cell_begin(cell), e0 = nb.cell_end(cell);
        const int b1 = nb.cell_begin(cell + 1), e1 = nb.cell_end(cell + 1);
        const int b2 = nb.cell_begin(cell + 2), e2 = nb.cell_end(cell + 2);
        o += 3;
        if (e0 == b1 && e1 == b2) {
          if (!f(std::max(lo, b0), e2)) return;
          continue;
        }
        if (!f(std::max(lo, b0), e0) || !f(std::max(lo, b1), e1) || !f(std::max(lo, b2), e2))
          return;
        continue;
      }
      ++o;
      if (!f(std::max(lo, nb.cell_begin(cell)), nb.cell_end(cell))) return;
    }
  }

  /// The candidates of i among one cell's entries [j, e), written from out[c] on while they fit
  /// in out[0, room) (branch-free: every candidate is stored at the cursor, which only a kept
  /// one advances; past the room they go to a dummy, or are only counted). Returns the cursor.
  template <class V>
  static int scan_cell(const V* r, const V& ri, int i, double reach2, bool self, int j, int e,
                       int* out, int c, int room) {
#ifdef NRT_PAIR_LIST_SIMD
    if constexpr (list_simd::enabled<V>) {
      for (; j < e; j += 8) {  // the cell's last block masked: no scalar rest
        const unsigned m = list_simd::keep8(r, j, ri, reach2, self, i, std::min(8, e - j));
        const int k = __builtin_popcount(m);
        if (c + k <= room) list_simd::store8(out + c, m, j);
        c += k;
      }
    }
#endif
    int dummy = 0;
    for (; j < e; ++j) {
      const V d = r[j] - ri;
      *(c < room ? out + c : &dummy) = j;  // kept or overwritten by the next kept one
      c += keep_pair(d, reach2, self, j, i);
    }
    return c;
  }

  /// 1 when j is a candidate of i: |d|^2 < reach2, and j != i unless `self`. Bitwise, so that
  /// GCC emits no branch on the distance (a mispredicted one per ~6 candidates cost 80 % of a
  /// Lennard-Jones step, bench/README.md).
  template <class V>
  static int keep_pair(const V& d, double reach2, bool self, int j, int i) {
    return static_cast<int>(list_simd::norm2(d) < reach2) & static_cast<int>(self | (j != i));
  }

  /// v.size() == size; when that needs more capacity, the old contents (never needed: every
  /// caller rewrites them) are freed first and the new capacity is size + room (not doubled).
  static void resize_exact(std::vector<int>& v, std::size_t size, std::size_t room) {
    if (size > v.capacity()) {
      std::vector<int>().swap(v);
      v.reserve(size + room);
    }
    v.resize(size);
  }

  /// The number of candidates of i within reach2 (branch-free).
  template <class NB, class V>
  static int count_within(const NB& nb, const V* r, int i, double reach2, bool self, int lo) {
    const V ri = r[i];
    int c = 0;
    for_each_range(nb, i, lo, [&](int j, const int e) {
#ifdef NRT_PAIR_LIST_SIMD
      if constexpr (list_simd::enabled<V>) {
        for (; j < e; j += 8)
          c += __builtin_popcount(list_simd::keep8(r, j, ri, reach2, self, i, std::min(8, e - j)));
      }
#endif
      for (; j < e; ++j) {
        const V d = r[j] - ri;
        c += keep_pair(d, reach2, self, j, i);
      }
      return true;
    });
    return c;
  }

  /// Writes the `count` candidates of i into out[0, count) (scan_cell, range by range); the
  /// ranges after the one holding the last candidate are not scanned.
  template <class NB, class V>
  static void fill_packed(const NB& nb, const V* r, int i, double reach2, bool self, int lo,
                          int* out, int count) {
    const V ri = r[i];
    int c = 0;
    if (count == 0) return;
    for_each_range(nb, i, lo, [&](int j, int e) {
      c = scan_cell(r, ri, i, reach2, self, j, e, out, c, count);
      return c < count;  // done once all are found
    });
  }

  int n_ = 0, slots_ = 0, passes_ = 0;
  int slack_shift_ = 4;     ///< one-pass regions: previous count + count >> slack_shift_ + 16
  std::vector<int> begin_;  ///< n + 1: first entry of each particle (packed: also the ends)
  std::vector<int> count_;  ///< recording layout: end entry of each particle
  bool packed_ = false;
  bool self_ = true;       ///< j == i is an entry (build's `self`)
  bool half_ = false;      ///< only j > i (build's `half`)
  mutable int span_ = -1;  ///< half_span(), once per build (-1: not yet)
  std::vector<int> index_;
};

}  // namespace nrt
