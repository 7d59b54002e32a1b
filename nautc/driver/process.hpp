#pragma once
/// Running external programs (the C++ compiler) without a shell.
///
/// Guarantees: the child's stdout and stderr go to `log_path` (never to nautc's own streams);
/// arguments are passed verbatim (no shell, so paths with spaces or quotes are safe).
#include <string>
#include <vector>

namespace naut::driver {

struct RunResult {
  bool started = false;  ///< false: the program could not be executed (see `error`)
  int exit_code = -1;    ///< the exit status, or 128 + signal
  std::string error;
};

RunResult run_program(const std::vector<std::string>& argv, const std::string& log_path);

/// Splits a command like "$CXX" ("ccache g++") on whitespace.
std::vector<std::string> split_command(const std::string& command);

/// The program's output when run with `args` (stdout and stderr together), "" on failure.
std::string program_output(std::vector<std::string> argv);

}  // namespace naut::driver
