#pragma once
/// Command-line options of a case executable (runtime-internal, see shared/design/executable.md).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nrt/state_base.hpp"

namespace nrt::cli {

struct Options {
  std::optional<std::string> out;
  std::optional<Format> format;
  int threads = 0;  ///< 0: OpenMP's default
  std::optional<std::uint64_t> seed;
  std::optional<double> end_time;
  std::optional<std::int64_t> max_steps;
  std::vector<std::pair<std::string, double>> sets;
  std::optional<std::string> restart;
  bool quiet = false;
  bool help = false;
};

/// Parses argv[1..argc). Returns an error message ("unknown option '--foo'") or "".
std::string parse(int argc, char** argv, Options& out);

/// The usage text for `program` (with the case's params and their default values).
std::string usage(const std::string& program, const std::vector<StateBase::ParamValue>& params);

}  // namespace nrt::cli
