#include "driver/build.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "driver/process.hpp"

namespace naut::driver {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> compiler_command() {
  const char* cxx = std::getenv("CXX");
  std::vector<std::string> cmd = split_command(cxx && *cxx ? cxx : "c++");
  if (cmd.empty()) cmd.push_back("c++");
  return cmd;
}

/// Size and modification time of a file ("" when missing): a cheap identity.
std::string file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "missing:" + path;
  return path + ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

/// The contents of every runtime header (generated code includes them).
std::string headers_identity(const Layout& layout) {
  std::string all;
  const std::string dir = layout.runtime_dir + "/nrt";
  for (const auto& rel : list_files(dir)) {
    ReadResult r = read_text_file(dir + "/" + rel);
    all += rel + "\n" + (r.text ? *r.text : r.error) + "\n";
  }
  return digest({all});
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& a : v) s += (s.empty() ? "" : " ") + a;
  return s;
}

int report_ice(const std::string& log, std::ostream& err) {
  err << "nautc: internal compiler error: the generated C++ did not compile; log saved to " << log
      << "\n";
  return 3;
}

}  // namespace

std::vector<std::string> compile_flags(const Layout& layout, const BuildOptions& opts) {
  std::vector<std::string> f = compiler_command();
  f.push_back("-std=c++20");
  const bool debug_o0 = opts.debug && !opts.opt_given;
  f.push_back("-O" + (debug_o0 ? std::string("0") : opts.opt));
  if (opts.native) f.push_back("-march=native");
  if (opts.debug) f.push_back("-g");
  f.push_back("-fopenmp");
  f.push_back("-w");  // generated code is ours: its warnings are not the user's business
  f.push_back("-I" + layout.runtime_dir);
  for (const char* inc : {"/usr/include/eigen3", "/usr/include/hdf5/serial"}) {
    f.push_back("-isystem");
    f.push_back(inc);
  }
  return f;
}

int build_executable(const std::string& source, const std::string& out_path,
                     const Layout& layout, const BuildOptions& opts, std::ostream& err) {
  const std::vector<std::string> flags = compile_flags(layout, opts);
  const std::vector<std::string> version_cmd = {flags.front(), "--version"};
  const std::string version = program_output(version_cmd);
  const std::string key = digest({source, join(flags), version, file_identity(layout.libnrt),
                                  headers_identity(layout)});
  const std::string root = cache_root();
  const std::string entry = root + "/" + key;
  const std::string cached_exe = entry + "/case";
  if (::access(cached_exe.c_str(), X_OK) == 0) {
    if (opts.verbose) err << "nautc: cache hit: " << cached_exe << "\n";
    std::string e = copy_file_atomic(cached_exe, out_path);
    if (!e.empty()) {
      err << "nautc: error: " << e << "\n";
      return 1;
    }
    return 0;
  }
  if (std::string e = make_directories(entry); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 3;
  }
  const std::string tag = std::to_string(::getpid());
  const std::string src = entry + "/case.cpp";
  const std::string tmp_exe = entry + "/case.tmp." + tag;
  const std::string log = entry + "/compile.log";
  if (std::string e = write_file_atomic(src, source); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 3;
  }
  std::vector<std::string> cmd = flags;
  cmd.insert(cmd.end(), {src, "-o", tmp_exe, layout.libnrt, "-lfmt",
                         "-L/usr/lib/x86_64-linux-gnu/hdf5/serial", "-lhdf5", "-lm"});
  if (opts.verbose) err << "nautc: cache miss: compiling: " << join(cmd) << "\n";
  const auto start = std::chrono::steady_clock::now();
  const std::string log_tmp = log + "." + tag;
  RunResult rr = run_program(cmd, log_tmp);
  std::error_code ec;
  fs::rename(log_tmp, log, ec);
  if (!rr.started) {
    err << "nautc: error: cannot run the C++ compiler '" << flags.front() << "': " << rr.error
        << " (set CXX to a C++20 compiler)\n";
    return 3;
  }
  if (rr.exit_code != 0 || ::access(tmp_exe.c_str(), X_OK) != 0) {
    fs::remove(tmp_exe, ec);
    return report_ice(log, err);
  }
  fs::rename(tmp_exe, cached_exe, ec);
  if (ec) {
    err << "nautc: error: cannot write '" << cached_exe << "': " << ec.message() << "\n";
    return 3;
  }
  if (opts.verbose) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    err << "nautc: compiled in " << s << " s\n";
  }
  if (std::string e = copy_file_atomic(cached_exe, out_path); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 1;
  }
  return 0;
}

}  // namespace naut::driver
