#pragma once
/// Helpers of the example tests: copy an example folder into a fresh work directory, compile a
/// case there with the real nautc (one shared build cache), run its executable, and read the
/// output files with nrt::io.
///
/// Needs: NAUTC_PATH, EXAMPLES_DIR and EXAMPLES_WORK (compile definitions).
/// Guarantees: every failure (nautc failing, the executable failing, a missing or unreadable
/// output) is reported as a gtest failure naming the command and its output; nothing is skipped.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "nrt/io.hpp"

namespace naut::examples {

namespace fs = std::filesystem;

/// The exit status and the combined stdout + stderr of a command.
struct Result {
  int code = -1;
  std::string out;
};

/// Runs `command` with /bin/sh in `dir`.
Result shell(const fs::path& dir, const std::string& command);

/// `'s'`, quoted for the shell.
std::string quote(const std::string& s);

/// A fresh copy of examples/NAME in the work directory, under the name `work_name`.
fs::path fresh_copy(const std::string& name, const std::string& work_name);

/// `nautc ARGS` in `dir` with the shared build cache; the result for the caller to check.
Result nautc(const fs::path& dir, const std::string& args);

/// Compiles DIR/CASE.ntl into DIR/EXE; adds a failure and returns false when nautc fails.
bool compile(const fs::path& dir, const std::string& ntl, const std::string& exe,
             const std::string& flags = "");

/// The summary line an executable prints last: "N particles, S steps, T s simulated in W s wall…".
struct Summary {
  long particles = -1, steps = -1;
  double simulated = -1, wall = -1;
};
std::optional<Summary> parse_summary(const std::string& output);

/// Every step_*.vtk of an output directory, in step order (a failure when there is none).
std::vector<fs::path> outputs(const fs::path& out_dir);

/// One output file (a failure, and an empty snapshot, when it does not read).
nrt::io::Snapshot read(const fs::path& file);

/// A global's first component (NaN and a failure when it is missing).
double global(const nrt::io::Snapshot& s, const std::string& name);

/// A per-particle field (a failure, and nullptr, when it is missing).
const nrt::io::Array* field(const nrt::io::Snapshot& s, const std::string& name);

}  // namespace naut::examples
