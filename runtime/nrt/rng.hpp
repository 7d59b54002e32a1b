#pragma once
/// nrt::uniform(seed, id, site, step, lo, hi): a counter-based random number, a pure function of
/// its four keys, so it is the same on any thread count, in any loop order and after a restart.
///
/// Needs: `site` distinct for every rand() call site in a case (the code generator numbers them),
/// `step` the time-step counter (0 during set-up), `id` the particle id (0 for a global).
/// Guarantees: each key is mixed by a bijective 64-bit finaliser (SplitMix64's, Stafford's "mix13")
/// and absorbed into a 64-bit state that is mixed again after each key, so distinct key tuples give
/// independent-looking 64-bit words; the top 53 bits make a double in [0, 1), mapped affinely to
/// [lo, hi). Tested: mean and variance of 10^6 draws, a 64-bin chi-square, the serial correlation
/// along each key, and identity across thread counts.
#include <cstdint>

namespace nrt {

namespace detail {
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace detail

/// The raw 64-bit word for the key (seed, id, site, step).
constexpr std::uint64_t random_bits(std::uint64_t seed, std::uint64_t id, std::uint64_t site,
                                    std::uint64_t step) {
  std::uint64_t h = detail::mix64(seed + 0x9e3779b97f4a7c15ULL);
  h = detail::mix64(h ^ detail::mix64(id + 0x632be59bd9b4e019ULL));
  h = detail::mix64(h ^ detail::mix64(site + 0xd6e8feb86659fd93ULL));
  h = detail::mix64(h ^ detail::mix64(step + 0x8cb92ba72f3d8dd7ULL));
  return h;
}

/// A double in [0, 1) for the key.
constexpr double uniform01(std::uint64_t seed, std::uint64_t id, std::uint64_t site,
                           std::uint64_t step) {
  return static_cast<double>(random_bits(seed, id, site, step) >> 11) * 0x1.0p-53;
}

/// A double in [lo, hi) (lo + (hi - lo) * u; may equal hi only through rounding).
constexpr double uniform(std::uint64_t seed, std::int64_t id, std::uint64_t site, std::int64_t step,
                         double lo, double hi) {
  return lo + (hi - lo) * uniform01(seed, static_cast<std::uint64_t>(id), site,
                                    static_cast<std::uint64_t>(step));
}

}  // namespace nrt
