#pragma once
/// How the generated loops share the particles among OpenMP threads.
///
/// Thresholds below which a loop runs serially (an OpenMP fork/join costs microseconds, and much
/// more on an oversubscribed machine). Generated loops write
///   unsigned failed = nrt::parallel_or(n > nrt::parallel_min, [&](unsigned& bad) {
///   #pragma omp for schedule(static) nowait                                  (per particle)
///     for (int i = 0; i < n; ++i) { ... bad |= ...; }
///   });
///   nrt::Chunks chunks(n);                                                    (pair passes)
///   unsigned failed = nrt::parallel_or(n > nrt::parallel_min_cells, [&](unsigned& bad) {
///     chunks.run([&](const int i_begin, const int i_end) { for (int i = i_begin; ...) ... });
///   });
/// Results never depend on this choice: every loop writes only its own particle's entries and
/// reductions use fixed chunks.
#include <algorithm>
#include <atomic>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace nrt {

#ifndef NRT_PARALLEL_MIN  // tests build variants with -DNRT_PARALLEL_MIN=0 to force threads
#define NRT_PARALLEL_MIN 4096
#endif
#ifndef NRT_PARALLEL_MIN_PAIR  // all-pairs passes (O(n) work per particle)
#define NRT_PARALLEL_MIN_PAIR 256
#endif
// Neighbour passes and pair-list builds: the 567-particle particle damper took 0.41 s on two
// threads against 0.32 s on one with 256 here (each pass wakes the sleeping second thread,
// GOMP_SPINCOUNT=1000), 0.32 s on both with 1024; the 1,165-particle evacuation gained then
// (2026-12-25 07:00), but took 26 ns/p-step on two threads against 21.7 on one at 09:22-10:18
// with another load on the second vCPU (bench/README.md).
#ifndef NRT_PARALLEL_MIN_CELLS
#define NRT_PARALLEL_MIN_CELLS 1024
#endif
inline constexpr int parallel_min = NRT_PARALLEL_MIN;
inline constexpr int parallel_min_pair = NRT_PARALLEL_MIN_PAIR;
inline constexpr int parallel_min_cells = NRT_PARALLEL_MIN_CELLS;

/// Runs f(flags) on a team of threads when `parallel` holds and more than one thread may run,
/// else once on the calling thread without entering OpenMP at all. (`#pragma omp parallel
/// if (false)` still builds and frees a team of one in libgomp: 2.2 µs per loop against 0.06 µs
/// this way, measured here; the 1165-particle evacuation case paid it for a dozen loops a step.)
/// Needs: f's loop is an orphaned `#pragma omp for` (it shares the team's iterations, or runs
/// all of them outside a team) or nrt::Chunks::run. Guarantees: f's `unsigned&` is its thread's
/// own flag word, starting at 0; the result ORs them.
template <class F>
unsigned parallel_or(bool parallel, F&& f) {
  unsigned all = 0;
#ifdef _OPENMP
  if (parallel && omp_get_max_threads() > 1) {
#pragma omp parallel reduction(| : all)
    f(all);
    return all;
  }
#endif
  f(all);
  return all;
}

/// parallel_or without flags: f() on a team when `parallel` holds and threads are available,
/// else on the calling thread outside OpenMP.
template <class F>
void parallel_run(bool parallel, F&& f) {
  (void)parallel_or(parallel, [&](unsigned&) { f(); });
}

/// The schedule of a pair pass: [0, n) in chunks. Each thread first runs, in order, the chunks
/// of the block that `schedule(static)` gives it in the per-particle loops, so the sums it
/// writes there are read back from its own core's cache (with `schedule(dynamic)` the
/// integrator after a DEM contact pass ran 3x slower on two threads). A thread that finishes
/// its block then takes what is left of the others', so a thread whose core is busy with
/// another process does not hold up the pass.
/// Needs: `run` called by every thread of one `#pragma omp parallel` region (or outside one:
/// then it runs everything). Guarantees: f(b, e) is called exactly once for each chunk, the
/// chunks tile [0, n).
class Chunks {
 public:
  static constexpr int max_blocks = 64;  ///< threads beyond it own no block (they only help)

  explicit Chunks(int n, int chunk = 32) : n_(n), chunk_(std::max(chunk, 1)) {}
  Chunks() = default;  ///< nothing to run until reset
  Chunks(const Chunks&) = delete;
  Chunks& operator=(const Chunks&) = delete;

  /// [0, n) in chunks again, none handed out yet (outside a parallel region).
  void reset(int n, int chunk = 32) {
    n_ = n;
    chunk_ = std::max(chunk, 1);
    for (auto& t : taken_) t.next.store(0, std::memory_order_relaxed);
  }

  template <class F>
  void run(F&& f) {
#ifdef _OPENMP
    const int threads = omp_get_num_threads(), me = omp_get_thread_num();
#else
    const int threads = 1, me = 0;
#endif
    const int blocks = std::min(threads, max_blocks);
    for (int k = 0; k < blocks; ++k) {  // my block first, then the others in turn
      const int u = (me + k) % blocks;
      const int q = n_ / blocks, r = n_ % blocks;  // libgomp's static split: the first r get q+1
      const int b = u * q + std::min(u, r), e = b + q + (u < r ? 1 : 0);
      for (;;) {
        const long lo = b + long(taken_[u].next.fetch_add(1, std::memory_order_relaxed)) * chunk_;
        if (lo >= e) break;
        f(int(lo), int(std::min<long>(lo + chunk_, e)));
      }
    }
  }

 private:
  struct alignas(64) Counter {
    std::atomic<int> next{0};  ///< the next chunk of this block to hand out
  };
  int n_ = 0, chunk_ = 1;
  Counter taken_[max_blocks];
};

}  // namespace nrt
