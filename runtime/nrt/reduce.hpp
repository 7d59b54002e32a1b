#pragma once
/// Deterministic reductions over particles: nrt::reduce_sum/mean/max/min(n, f), f(i) the value of
/// particle i (double, Vec<D> or Mat<D>; max/min: double only).
///
/// Needs: f callable from several threads at once (a pure read of the state); called outside an
/// OpenMP parallel region (inside one it runs serially, with the same result).
/// Guarantees: [0, n) is cut into fixed chunks of `reduce_chunk` particles, independent of the
/// thread count; each chunk is summed in index order and the chunk results are then added in
/// chunk order, so the result has the same bits on any number of threads. n == 0 gives sum 0,
/// mean 0, max -inf, min +inf. NaN propagates through max/min.
#include <limits>
#include <type_traits>
#include <vector>

#include "nrt/math.hpp"
#include "nrt/parallel.hpp"

namespace nrt {

inline constexpr int reduce_chunk = 2048;

namespace detail {
/// Per-type scratch for chunk results, reused across calls (no allocation in the steady state).
template <class T>
T* reduce_scratch(int chunks) {
  static thread_local std::vector<T> buffer;
  if (static_cast<int>(buffer.size()) < chunks) buffer.resize(chunks);
  return buffer.data();
}

/// The chunked reduction: `init` is the identity, `op(acc, x)` combines.
template <class T, class F, class Op>
T reduce_chunks(int n, T init, F&& f, Op op) {
  const int chunks = (n + reduce_chunk - 1) / reduce_chunk;
  if (chunks <= 1) {
    T acc = init;
    for (int i = 0; i < n; ++i) acc = op(acc, f(i));
    return acc;
  }
  T* part = reduce_scratch<T>(chunks);
  parallel_run(n > parallel_min, [&] {
#pragma omp for schedule(static) nowait
    for (int c = 0; c < chunks; ++c) {
      const int end = c == chunks - 1 ? n : (c + 1) * reduce_chunk;
      T acc = init;
      for (int i = c * reduce_chunk; i < end; ++i) acc = op(acc, f(i));
      part[c] = acc;
    }
  });
  T acc = part[0];
  for (int c = 1; c < chunks; ++c) acc = op(acc, part[c]);
  return acc;
}
}  // namespace detail

template <class F>
auto reduce_sum(int n, F&& f) {
  using T = std::decay_t<decltype(f(0))>;
  return detail::reduce_chunks<T>(n, T{}, f, [](const T& a, const T& b) { return a + b; });
}

template <class F>
auto reduce_mean(int n, F&& f) {
  using T = std::decay_t<decltype(f(0))>;
  if (n == 0) return T{};
  return reduce_sum(n, f) / static_cast<double>(n);
}

template <class F>
double reduce_max(int n, F&& f) {
  return detail::reduce_chunks<double>(n, -std::numeric_limits<double>::infinity(), f,
                                       [](double a, double b) { return nrt::max(a, b); });
}

template <class F>
double reduce_min(int n, F&& f) {
  return detail::reduce_chunks<double>(n, std::numeric_limits<double>::infinity(), f,
                                       [](double a, double b) { return nrt::min(a, b); });
}

}  // namespace nrt
