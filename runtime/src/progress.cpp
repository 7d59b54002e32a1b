// Progress lines on stderr and the summary's number format.
#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace nrt::progress {

std::string rate(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return fmt::format("{:g}", x);
  int e = static_cast<int>(std::floor(std::log10(x)));
  double m = x / std::pow(10.0, e);
  if (std::round(m * 100.0) >= 1000.0) {  // 9.995 rounds up to 10.00
    m /= 10.0;
    ++e;
  }
  return fmt::format("{:.2f}e{}", m, e);
}

Reporter::Reporter(bool tty, bool quiet) : tty_(tty), quiet_(quiet) {}

void Reporter::start(double t0, std::int64_t step0, double t_end, std::int64_t end_steps) {
  run_ = {t0, t_end, step0, end_steps};
  start_ = last_ = std::chrono::steady_clock::now();
}

double fraction_done(const Span& run, double t, std::int64_t step) {
  double done = -1.0;
  if (std::isfinite(run.t_end) && run.t_end > run.t0) done = (t - run.t0) / (run.t_end - run.t0);
  if (run.end_steps > run.step0) {
    const double by_steps =
        static_cast<double>(step - run.step0) / static_cast<double>(run.end_steps - run.step0);
    done = std::max(done, by_steps);
  }
  return done < 0.0 ? -1.0 : std::min(done, 1.0);
}

std::string progress_line(const Span& run, double t, std::int64_t step, double particle_steps,
                          double wall) {
  std::string s = fmt::format("t = {:.6g}", t);
  if (std::isfinite(run.t_end)) s += fmt::format(" / {:g}", run.t_end);
  if (run.end_steps >= 0)
    s += fmt::format(", step {} / {}", step, run.end_steps);
  else
    s += fmt::format(", step {}", step);
  s += fmt::format(", {} particle-steps/s", rate(wall > 0 ? particle_steps / wall : 0.0));
  const double done = fraction_done(run, t, step);
  if (done > 0.0) s += fmt::format(", ETA {:.1f} s", wall * (1.0 - done) / done);
  return s;
}

std::string summary_line(int particles, std::int64_t steps, double simulated, double wall,
                         double particle_steps) {
  return fmt::format(
      "{} particles, {} steps, {:g} s simulated in {:.3g} s wall: {} particle-steps/s", particles,
      steps, simulated, wall, rate(wall > 0 ? particle_steps / wall : 0.0));
}

std::string Reporter::line(double t, std::int64_t step, double particle_steps) const {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return progress_line(run_, t, step, particle_steps, wall);
}

void Reporter::step(double t, std::int64_t step, double particle_steps) {
  if (quiet_ || !tty_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  std::fprintf(stderr, "\r%s\033[K", line(t, step, particle_steps).c_str());
  std::fflush(stderr);
  dirty_ = true;
}

void Reporter::output(double t, std::int64_t step, double particle_steps, const std::string& file) {
  if (quiet_ || tty_) return;
  std::fprintf(stderr, "%s: %s\n", line(t, step, particle_steps).c_str(), file.c_str());
}

void Reporter::clear() {
  if (!dirty_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  dirty_ = false;
}

}  // namespace nrt::progress
