#pragma once
/// Helpers of the end-to-end codegen tests (verlet_e2e_test.cpp, half_e2e_test.cpp,
/// half_cells_e2e_test.cpp): run a command in a work directory, read back what it wrote and
/// compare fields.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "nrt/io.hpp"

namespace naut::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `cmd` in `dir`; returns the exit code, stderr in `err`.
inline int run_in(const std::string& dir, const std::string& cmd, std::string* err = nullptr) {
  const std::string full = "cd '" + dir + "' && " + cmd + " 2>'" + dir + "/.err'";
  const int status = std::system(full.c_str());
  if (err) *err = slurp(dir + "/.err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The snapshot at `dir`/`path`; a test failure (and an empty snapshot) if it does not read.
inline nrt::io::Snapshot read_in(const std::string& dir, const std::string& path) {
  auto got = nrt::io::read_snapshot(dir + "/" + path);
  if (auto* e = std::get_if<nrt::io::Error>(&got)) ADD_FAILURE() << e->message;
  return std::get_if<nrt::io::Snapshot>(&got) ? std::get<nrt::io::Snapshot>(got)
                                              : nrt::io::Snapshot{};
}

/// max |x - y| / max |y| over one field's values (1 when either is missing or the sizes differ).
inline double relative_difference(const nrt::io::Array* x, const nrt::io::Array* y) {
  EXPECT_TRUE(x && y);
  if (!x || !y || x->data.size() != y->data.size()) return 1.0;
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < x->data.size(); ++k) {
    diff = std::max(diff, std::abs(x->data[k] - y->data[k]));
    scale = std::max(scale, std::abs(y->data[k]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

}  // namespace naut::test
