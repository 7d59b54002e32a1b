#pragma once
/// Progress reporting of a running case (runtime-internal): a `\r`-updated line on a terminal,
/// one line per output otherwise, nothing with --quiet; and the summary line's number format.
#include <chrono>
#include <cstdint>
#include <string>

namespace nrt::progress {

/// "1.40e6" (three significant digits, no '+', no leading zeros in the exponent); plain "%g"
/// for 0.
std::string rate(double x);

/// Where a run started and where it ends (by time, by steps or both).
struct Span {
  double t0 = 0.0, t_end = 0.0;  ///< t_end may be inf
  std::int64_t step0 = 0;
  std::int64_t end_steps = -1;  ///< the step count it stops at (case end or --max-steps), -1: none
};

/// The fraction of the run done at (t, step): the larger of the time and the step fraction
/// (the limit reached first), in [0, 1]; -1 when neither limit is known.
double fraction_done(const Span& run, double t, std::int64_t step);

/// "t = 0.25 / 1, step 500, 1.40e6 particle-steps/s, ETA 3.0 s" after `wall` seconds.
std::string progress_line(const Span& run, double t, std::int64_t step, double particle_steps,
                          double wall);

/// "567 particles, 2000 steps, 1 s simulated in 0.81 s wall: 1.40e6 particle-steps/s".
std::string summary_line(int particles, std::int64_t steps, double simulated, double wall,
                         double particle_steps);

class Reporter {
 public:
  /// `tty`: stderr is a terminal; `quiet`: print nothing.
  Reporter(bool tty, bool quiet);
  /// The run starts at (t0, step0); it ends at t_end (may be inf) or after end_steps (-1: none).
  void start(double t0, std::int64_t step0, double t_end, std::int64_t end_steps);
  /// After each step: rewrites the terminal line at most every 0.25 s.
  void step(double t, std::int64_t step, double particle_steps);
  /// After each output: a line (not on a terminal) naming the file.
  void output(double t, std::int64_t step, double particle_steps, const std::string& file);
  /// Clears the terminal line before other messages or the summary.
  void clear();

 private:
  std::string line(double t, std::int64_t step, double particle_steps) const;
  bool tty_, quiet_;
  bool dirty_ = false;
  Span run_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace nrt::progress
