#pragma once
/// Thresholds below which a particle loop runs serially (an OpenMP fork/join costs microseconds,
/// and much more on an oversubscribed machine). Generated loops write
///   #pragma omp parallel for schedule(static) if (n > nrt::parallel_min)        (per particle)
///   #pragma omp parallel for schedule(dynamic, 32) if (n > nrt::parallel_min_pair)  (pair passes)
/// Results never depend on this choice: every loop writes only its own particle's entries and
/// reductions use fixed chunks.
namespace nrt {

#ifndef NRT_PARALLEL_MIN  // tests build variants with -DNRT_PARALLEL_MIN=0 to force threads
#define NRT_PARALLEL_MIN 4096
#endif
#ifndef NRT_PARALLEL_MIN_PAIR
#define NRT_PARALLEL_MIN_PAIR 256
#endif
inline constexpr int parallel_min = NRT_PARALLEL_MIN;
inline constexpr int parallel_min_pair = NRT_PARALLEL_MIN_PAIR;

}  // namespace nrt
