#pragma once
// Helpers for the reliability tests: run a program as a child (argv, no shell), compile a case
// with the build tree's nautc through a shared cache, and check an output directory.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "nrt/io.hpp"

namespace naut::rely {

namespace fs = std::filesystem;

struct Result {
  int code = -1;  ///< exit code, or 128 + signal
  std::string out, err;
  long max_rss_kb = 0;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// A fresh working directory for one test under the build tree.
inline fs::path workdir(const std::string& name) {
  const fs::path d = fs::path(RELY_WORK) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Starts `exe args...` in `dir` with stdout/stderr to files there; `env` entries are NAME=VALUE.
inline pid_t spawn(const fs::path& dir, const std::string& exe,
                   const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  std::fflush(nullptr);  // no buffered output of the parent is written twice
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(99);
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    if (!freopen(".stdout", "w", stdout) || !freopen(".stderr", "w", stderr)) _exit(98);
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(97);
  }
  return pid;
}

inline Result finish(const fs::path& dir, pid_t pid) {
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir / ".stdout");
  r.err = slurp(dir / ".stderr");
  r.max_rss_kb = ru.ru_maxrss;
  return r;
}

inline Result run(const fs::path& dir, const std::string& exe, const std::vector<std::string>& args,
                  const std::vector<std::string>& env = {}) {
  return finish(dir, spawn(dir, exe, args, env));
}

/// nautc ARGS in `dir` with the shared build cache (a case compiled by an earlier test process
/// is a cache hit).
inline Result nautc(const fs::path& dir, std::vector<std::string> args) {
  return run(dir, NAUTC_PATH, std::move(args), {"XDG_CACHE_HOME=" RELY_WORK "/cache"});
}

/// Copies cases/NAME.ntl (and `extra` files) into `dir` and compiles it to dir/NAME.
/// Returns the executable's path, or "" after a test failure.
inline std::string compile(const fs::path& dir, const std::string& name,
                           const std::vector<std::string>& extra = {},
                           const std::vector<std::string>& flags = {}) {
  for (const auto& f : extra)
    fs::copy_file(fs::path(RELY_CASES) / f, dir / f, fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(RELY_CASES) / (name + ".ntl"), dir / (name + ".ntl"),
                fs::copy_options::overwrite_existing);
  std::vector<std::string> args{name + ".ntl", "-o", name, "--no-native", "--opt", "1"};
  args.insert(args.end(), flags.begin(), flags.end());
  const Result r = nautc(dir, args);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.code == 0 ? (dir / name).string() : "";
}

/// Every regular file below `dir` (sorted).
inline std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> v;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

/// Every output in `dir` parses (.vtk and .h5 with read_snapshot; .pvd/.xdmf are complete XML
/// documents) and no temporary is left behind. Returns a description of the first problem, or "".
inline std::string check_outputs(const fs::path& dir) {
  for (const auto& f : files_in(dir)) {
    const std::string name = f.filename().string();
    if (name.find(".tmp") != std::string::npos) return "temporary left: " + f.string();
    const auto ext = f.extension();
    if (ext == ".vtk" || ext == ".h5") {
      auto got = nrt::io::read_snapshot(f.string());
      if (auto* e = std::get_if<nrt::io::Error>(&got)) return e->message;
    } else if (ext == ".pvd" || ext == ".xdmf") {
      const std::string text = slurp(f);
      const std::string close = ext == ".pvd" ? "</VTKFile>" : "</Xdmf>";
      if (text.find(close) == std::string::npos) return "truncated: " + f.string();
    }
  }
  return "";
}

/// The snapshots step_*.vtk of an output directory, in order.
inline std::vector<fs::path> vtk_outputs(const fs::path& dir) {
  std::vector<fs::path> v;
  for (const auto& f : files_in(dir))
    if (f.extension() == ".vtk") v.push_back(f);
  return v;
}

inline nrt::io::Snapshot load(const fs::path& p) {
  auto got = nrt::io::read_snapshot(p.string());
  if (auto* e = std::get_if<nrt::io::Error>(&got)) {
    ADD_FAILURE() << e->message;
    return {};
  }
  return std::get<nrt::io::Snapshot>(got);
}

}  // namespace naut::rely
