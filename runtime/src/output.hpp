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
