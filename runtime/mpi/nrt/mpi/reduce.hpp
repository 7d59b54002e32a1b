#pragma once
/// Reductions across ranks whose result has the same bits on any number of ranks and threads,
/// and the ring pass of positions and masses for all-pairs operators.
///
/// Needs: f(i) a pure read of the state (called from several threads). Guarantees:
///   - `ExactSum` accumulates doubles *exactly* (a 2240-bit fixed-point integer in 32-bit digits,
///     Kulisch-style): integer addition is associative, so neither the order of the particles
///     nor their distribution over ranks or threads changes the result; the final value is the
///     exact sum correctly rounded to double (NaN if any term is NaN, +-inf as IEEE would give);
///   - `sum(c, n, f)` / `mean` (double, Vec, Mat: per component) use it with one MPI_Allreduce of
///     64-bit integers; the mean divides the exact sum by the global count (64-bit);
///   - `max` / `min` are exact anyway (MPI_MAX on doubles) and propagate NaN like nrt::max;
///   - results differ from the serial nrt::reduce_sum only by that sum's rounding (it adds in
///     chunks of 2048 in index order); max/min are identical;
///   - `agree_dt` is the minimum over ranks (a dt computed from globals is already equal);
///   - `ring_pass` calls f(origin, r, m, count) for every rank's block of positions and masses:
///     the own block first, then those of rank-1, rank-2, ... (each block travels once around the
///     ring while f runs on the previous one); memory: two blocks, never the global arrays.
///     Sum with `Compensated` per particle to make the result (nearly always) independent of
///     the visiting order.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "nrt/math.hpp"
#include "nrt/mpi/comm.hpp"
#include "nrt/tensor.hpp"

namespace nrt::mpi {

__extension__ typedef unsigned __int128 uint128;  // GCC/Clang: exact digit arithmetic

/// An exact accumulator of doubles.
class ExactSum {
 public:
  static constexpr int limbs = 70;  // 32 bits each: bit 0 weighs 2^-1088
  static constexpr int bias = -1088;
  void add(double x) {
    if (x == 0.0) return;
    if (!std::isfinite(x)) {
      (x != x ? nan_ : x > 0 ? pos_inf_ : neg_inf_) += 1;
      return;
    }
    int e = 0;
    const double f = std::frexp(x, &e);  // x = f * 2^e, 0.5 <= |f| < 1
    auto m = static_cast<std::int64_t>(std::ldexp(f, 53));
    e -= 53;
    if (e < -1074) {  // subnormal: m has trailing zeros
      m >>= (-1074 - e);
      e = -1074;
    }
    const int p = e - bias, limb = p / 32, shift = p % 32;
    const bool neg = m < 0;
    const uint128 v = static_cast<uint128>(neg ? -m : m) << shift;
    const auto d0 = static_cast<std::int64_t>(v & 0xffffffffu);
    const auto d1 = static_cast<std::int64_t>((v >> 32) & 0xffffffffu);
    const auto d2 = static_cast<std::int64_t>(v >> 64);
    if (neg) {
      digit_[limb] -= d0, digit_[limb + 1] -= d1, digit_[limb + 2] -= d2;
    } else {
      digit_[limb] += d0, digit_[limb + 1] += d1, digit_[limb + 2] += d2;
    }
    if (++adds_ >= (1 << 30)) normalise();
  }
  /// Adds another accumulator (exact).
  void merge(const ExactSum& o);
  /// Carries every digit into [0, 2^32) but the top one (which keeps the sign).
  void normalise();
  /// The exact sum rounded to the nearest double.
  double value() const;
  /// Collective: the sum of every rank's accumulator (on every rank).
  void allreduce(const Comm& c);
  /// The same for several accumulators in one MPI_Allreduce.
  static void allreduce(const Comm& c, ExactSum* sums, int count);

 private:
  std::array<std::int64_t, limbs> digit_{};
  std::int64_t nan_ = 0, pos_inf_ = 0, neg_inf_ = 0, adds_ = 0;
};

/// Neumaier's compensated sum (for per-particle sums over blocks of other ranks).
template <class T>
struct Compensated {
  T s{}, c{};
  void add(const T& x) {
    double* sp = tensor_ptr(s);
    double* cp = tensor_ptr(c);
    const double* xp = tensor_ptr(x);
    for (int k = 0; k < components(); ++k) {
      const double t = sp[k] + xp[k];
      cp[k] += std::abs(sp[k]) >= std::abs(xp[k]) ? (sp[k] - t) + xp[k] : (xp[k] - t) + sp[k];
      sp[k] = t;
    }
  }
  T value() const { return s + c; }

 private:
  static constexpr int components() { return static_cast<int>(sizeof(T) / sizeof(double)); }
  static double* tensor_ptr(T& v) { return reinterpret_cast<double*>(&v); }
  static const double* tensor_ptr(const T& v) { return reinterpret_cast<const double*>(&v); }
};

namespace detail {
template <class T>
constexpr int doubles_of() {
  return static_cast<int>(sizeof(T) / sizeof(double));
}
/// Exact per-component sums of f(i), i < n, over this rank's threads, then over all ranks.
template <class T, class F>
T exact_sum(const Comm& c, int n, F&& f) {
  constexpr int k = doubles_of<T>();
  std::array<ExactSum, k> acc{};
#pragma omp parallel if (n > 8192)
  {
    std::array<ExactSum, k> mine{};
#pragma omp for schedule(static) nowait
    for (int i = 0; i < n; ++i) {
      const T v = f(i);
      const double* p = reinterpret_cast<const double*>(&v);
      for (int q = 0; q < k; ++q) mine[q].add(p[q]);
    }
#pragma omp critical(nrt_mpi_exact_sum)
    for (int q = 0; q < k; ++q) acc[q].merge(mine[q]);
  }
  ExactSum::allreduce(c, acc.data(), k);
  T out{};
  double* p = reinterpret_cast<double*>(&out);
  for (int q = 0; q < k; ++q) p[q] = acc[q].value();
  return out;
}
double max_all(const Comm& c, double local);  // NaN-propagating
}  // namespace detail

/// Global sum over every rank's particles [0, n): same bits on any rank or thread count.
template <class F>
auto sum(const Comm& c, int n, F&& f) {
  using T = std::decay_t<decltype(f(0))>;
  return detail::exact_sum<T>(c, n, f);
}

/// Global mean: the exact sum divided by the global particle count (0 when there are none).
template <class F>
auto mean(const Comm& c, int n, F&& f) {
  using T = std::decay_t<decltype(f(0))>;
  const T s = detail::exact_sum<T>(c, n, f);
  const std::int64_t total = sum_i64(c, n);
  return total == 0 ? T{} : s / static_cast<double>(total);
}

template <class F>
double max(const Comm& c, int n, F&& f) {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) m = nrt::max(m, static_cast<double>(f(i)));
  return detail::max_all(c, m);
}

template <class F>
double min(const Comm& c, int n, F&& f) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) m = nrt::min(m, static_cast<double>(f(i)));
  return -detail::max_all(c, -m);
}

/// The dt every rank uses: the minimum of the ranks' values (NaN if any is NaN).
inline double agree_dt(const Comm& c, double dt) {
  return -detail::max_all(c, -dt);
}

/// One block of a ring pass: `count` particles of rank `origin`, positions and masses.
template <int D>
struct Block {
  int origin = 0;
  std::int64_t count = 0;
  const Vec<D>* r = nullptr;
  const double* m = nullptr;
  bool own = false;  ///< this rank's own block: index j is particle j of this rank (j == i is i)
};

void ring_shift(const Comm& c, const std::vector<double>& out, std::vector<double>& in,
                std::int64_t in_doubles, std::vector<MPI_Request>& req);

/// Collective: f(block) for the block of every rank (own first, then rank-1, rank-2, ...).
template <int D, class F>
void ring_pass(const Comm& c, const Vec<D>* r, const double* m, int n, F&& f) {
  std::vector<std::int64_t> counts(static_cast<std::size_t>(c.size));
  const std::int64_t mine = n;
  MPI_Allgather(&mine, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, c.comm);
  constexpr int w = D + 1;
  std::vector<double> cur(static_cast<std::size_t>(n) * w), next;
  for (int i = 0; i < n; ++i) {
    std::memcpy(&cur[static_cast<std::size_t>(i) * w], &r[i], sizeof(Vec<D>));
    cur[static_cast<std::size_t>(i) * w + D] = m[i];
  }
  std::vector<Vec<D>> br;
  std::vector<double> bm;
  for (int hop = 0; hop < c.size; ++hop) {
    const int origin = ((c.rank - hop) % c.size + c.size) % c.size;
    const int from = ((origin - 1) % c.size + c.size) % c.size;  // the next block's origin
    std::vector<MPI_Request> req;
    if (hop + 1 < c.size) ring_shift(c, cur, next, counts[from] * w, req);
    const auto count = counts[origin];
    br.resize(static_cast<std::size_t>(count));
    bm.resize(static_cast<std::size_t>(count));
    for (std::int64_t k = 0; k < count; ++k) {
      std::memcpy(&br[k], &cur[static_cast<std::size_t>(k) * w], sizeof(Vec<D>));
      bm[k] = cur[static_cast<std::size_t>(k) * w + D];
    }
    f(Block<D>{origin, count, br.data(), bm.data(), hop == 0});
    if (!req.empty()) MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
    cur.swap(next);
  }
}

}  // namespace nrt::mpi
