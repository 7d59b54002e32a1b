#pragma once
/// The output series of a run (runtime-internal): VTK files + CASE.pvd, or CASE.h5 + CASE.xdmf,
/// or nothing. On a restart the series is continued: the .pvd keeps the entries before the
/// restart's output index, the .h5 keeps its groups (later ones are replaced as they are written).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nrt/io.hpp"
#include "nrt/state_base.hpp"

namespace nrt {

/// k * interval, rounded as if computed in decimal when the interval has a short decimal form
/// (multiple(3, 0.1) is 0.3, not 0.30000000000000004); else the plain product.
double multiple(std::int64_t k, double interval);

/// The output times: the k-th output after the anchor is at anchor + multiple(k, interval), so
/// rounding never accumulates; when the interval changes value the schedule is re-anchored at
/// the output that saw the change.
class OutputClock {
 public:
  /// The time of the output after the one at `now` (an output time, or the start), with the
  /// interval `interval` (> 0) evaluated at `now`.
  double next(double now, double interval);
  /// The schedule's state, for a restart that continues it bit for bit.
  struct State {
    double anchor = 0.0, interval = 0.0;
    std::int64_t count = 0;  ///< outputs scheduled since the anchor (0: not started)
  };
  State state() const { return st_; }
  void restore(const State& s) { st_ = s; }

 private:
  State st_;
};

class Output {
 public:
  std::optional<io::Error> open(Format format, const std::string& dir, const std::string& name,
                                bool restart, std::int64_t first_index);
  /// Writes one output step; `file` names what was written (for messages).
  std::optional<io::Error> write(const io::SnapshotView& v, std::string& file);
  bool enabled() const { return format_ != Format::none; }
  const std::string& last() const { return last_; }

 private:
  void load_pvd(std::int64_t first_index);
  Format format_ = Format::none;
  std::string dir_, name_, last_;
  std::vector<std::pair<double, std::string>> pvd_;
  io::H5Series h5_;
};

}  // namespace nrt
