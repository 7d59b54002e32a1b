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
  t0_ = t0;
  step0_ = step0;
  t_end_ = t_end;
  end_steps_ = end_steps;
  start_ = last_ = std::chrono::steady_clock::now();
}

std::string Reporter::line(double t, std::int64_t step, double particle_steps) const {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string s = fmt::format("t = {:.6g}", t);
  if (std::isfinite(t_end_)) s += fmt::format(" / {:g}", t_end_);
  s += fmt::format(", step {}, {} particle-steps/s", step,
                   rate(wall > 0 ? particle_steps / wall : 0.0));
  double done = -1.0;  // fraction of the run done
  if (std::isfinite(t_end_) && t_end_ > t0_) done = (t - t0_) / (t_end_ - t0_);
  if (end_steps_ > step0_) {
    const double by_steps =
        static_cast<double>(step - step0_) / static_cast<double>(end_steps_ - step0_);
    done = done < 0 ? by_steps : std::max(done, by_steps);
  }
  if (done > 0.0 && done <= 1.0) s += fmt::format(", ETA {:.1f} s", wall * (1.0 - done) / done);
  return s;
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
