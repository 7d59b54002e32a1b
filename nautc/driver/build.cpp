#include "driver/build.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "driver/process.hpp"

namespace naut::driver {

namespace fs = std::filesystem;

namespace {

// Debian 12's Open MPI and HDF5 (serial and parallel side by side: shared/design/mpi.md).
constexpr const char* kMpiInclude = "/usr/lib/x86_64-linux-gnu/openmpi/include";
constexpr const char* kMpiInclude2 = "/usr/lib/x86_64-linux-gnu/openmpi/include/openmpi";
constexpr const char* kHdf5Serial = "/usr/include/hdf5/serial";
constexpr const char* kHdf5Parallel = "/usr/include/hdf5/openmpi";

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
std::string headers_identity(const Layout& layout, bool mpi) {
  std::string all;
  std::vector<std::string> dirs = {layout.runtime_dir + "/nrt"};
  if (mpi) dirs.push_back(layout.runtime_dir + "/mpi/nrt");
  for (const auto& dir : dirs)
    for (const auto& rel : list_files(dir)) {
      ReadResult r = read_text_file(dir + "/" + rel);
      all += dir + "/" + rel + "\n" + (r.text ? *r.text : r.error) + "\n";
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

std::string with_optional_headers(std::string source) {
  if (source.find("nrt::eigvals(") == std::string::npos ||
      source.find("#include \"nrt/linalg.hpp\"") != std::string::npos)
    return source;
  // After nrt/case.hpp, which must stay the first #include (the precompiled header).
  const std::string first = "#include \"nrt/case.hpp\"\n";
  std::size_t at = source.find(first);
  at = at == std::string::npos ? 0 : at + first.size();
  source.insert(at, "#include \"nrt/linalg.hpp\"  // eigvals(): Eigen\n");
  return source;
}

std::vector<std::string> compile_flags(const Layout& layout, const BuildOptions& opts) {
  std::vector<std::string> f = compiler_command();
  f.push_back("-std=c++20");
  const bool debug_o0 = opts.debug && !opts.opt_given;
  f.push_back("-O" + (debug_o0 ? std::string("0") : opts.opt));
  if (opts.native) f.push_back("-march=native");
  if (opts.debug) f.push_back("-g");
  f.push_back("-fopenmp");
  // Nothing reads errno; without it sqrt/pow need not keep a scalar error path, so loops with
  // a sqrt vectorise (gravity 16k: 3x; DEM bed: -17%).
  f.push_back("-fno-math-errno");
  f.push_back("-w");  // generated code is ours: its warnings are not the user's business
  f.push_back("-I" + layout.runtime_dir);
  if (opts.mpi) {  // Open MPI without its wrapper (mpicxx --showme, minus the C++ bindings)
    f.insert(f.end(), {"-DNRT_MPI", "-DOMPI_SKIP_MPICXX=1", "-I" + layout.runtime_dir + "/mpi"});
    for (const char* inc : {kMpiInclude, kMpiInclude2}) f.insert(f.end(), {"-isystem", inc});
  }
  // Never both HDF5 flavours in one executable: the MPI runtime is built against parallel HDF5.
  for (const char* inc : {"/usr/include/eigen3", opts.mpi ? kHdf5Parallel : kHdf5Serial}) {
    f.push_back("-isystem");
    f.push_back(inc);
  }
  return f;
}

std::vector<std::string> runtime_archives(const Layout& layout, bool mpi) {
  if (!mpi) return {layout.libnrt};
  return {layout.mpi_lib_dir + "/libnrt_mpi.a", layout.mpi_lib_dir + "/libnrt.a"};
}

namespace {

/// Where this build's files go: the cache entry, or (cache not writable) a private temporary
/// directory that is not reused.
std::string work_dir(const std::string& key, bool verbose, std::ostream& err) {
  const std::string entry = cache_root() + "/" + key;
  if (make_directories(entry).empty()) return entry;
  char tmpl[] = "/tmp/nautc-build-XXXXXX";
  const char* dir = ::mkdtemp(tmpl);
  if (verbose)
    err << "nautc: the cache '" << cache_root() << "' is not writable; building in "
        << (dir ? dir : "?") << "\n";
  return dir ? dir : "";
}

/// Compiles `source` in `dir` into `dir`/case; returns an exit code (0 ok).
int compile_in(const std::string& dir, const std::string& source,
               const std::vector<std::string>& flags, const Layout& layout,
               const BuildOptions& opts, std::ostream& err) {
  const std::string tag = std::to_string(::getpid());
  const std::string src = dir + "/case.cpp", tmp_exe = dir + "/case.tmp." + tag;
  const std::string log = dir + "/compile.log", log_tmp = log + "." + tag;
  if (std::string e = write_file_atomic(src, source); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 3;
  }
  std::vector<std::string> cmd = flags;
  cmd.insert(cmd.end(), {src, "-o", tmp_exe});
  for (const auto& a : runtime_archives(layout, opts.mpi)) cmd.push_back(a);
  cmd.push_back("-lfmt");
  if (opts.mpi)
    cmd.insert(cmd.end(), {"-L/usr/lib/x86_64-linux-gnu/hdf5/openmpi", "-lhdf5",
                           "-L/usr/lib/x86_64-linux-gnu/openmpi/lib", "-lmpi", "-lm"});
  else  // libnrt loads lib/libnrt_hdf5.so on first HDF5 use (runtime/src/h5_module.hpp)
    cmd.insert(cmd.end(), {"-Wl,-rpath," + parent_dir(layout.libnrt), "-lm"});
  if (opts.verbose) err << "nautc: cache miss: compiling: " << join(cmd) << "\n";
  const auto start = std::chrono::steady_clock::now();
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
  fs::rename(tmp_exe, dir + "/case", ec);
  if (ec) {
    err << "nautc: error: cannot write '" << dir << "/case': " << ec.message() << "\n";
    return 3;
  }
  if (opts.verbose)
    err << "nautc: compiled in "
        << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
        << " s\n";
  return 0;
}

int deliver(const std::string& exe, const std::string& out_path, std::ostream& err) {
  if (std::string e = copy_file_atomic(exe, out_path); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

std::string pch_root(const Layout& layout) {
  return parent_dir(layout.libnrt) + "/pch";
}

std::string pch_dir(const Layout& layout, const std::vector<std::string>& flags,
                    const std::string& version, const std::string& headers) {
  return pch_root(layout) + "/" + digest({join(flags), version, headers});
}

namespace {

/// GCC looks for DIR/nrt/case.hpp.gch in each include directory before DIR/nrt/case.hpp; clang
/// does not, so only GCC gets one.
bool compiler_is_gcc(const std::string& version) {
  return version.find("clang") == std::string::npos &&
         (version.find("g++") != std::string::npos || version.find("GCC") != std::string::npos ||
          version.find("Free Software Foundation") != std::string::npos);
}

/// `flags` with DIR (a prepared precompiled header) searched before the runtime directory, or
/// unchanged when there is none for exactly these flags, compiler and headers.
std::vector<std::string> with_pch(std::vector<std::string> flags, const Layout& layout,
                                  const std::string& version, const std::string& headers,
                                  bool verbose, std::ostream& err) {
  const std::string dir = pch_dir(layout, flags, version, headers);
  if (::access((dir + "/nrt/case.hpp.gch").c_str(), R_OK) != 0) return flags;
  const auto at = std::find(flags.begin(), flags.end(), "-I" + layout.runtime_dir);
  if (at == flags.end()) return flags;
  flags.insert(at, "-I" + dir);
  if (verbose) err << "nautc: precompiled runtime header: " << dir << "\n";
  return flags;
}

}  // namespace

int prepare_pch(const Layout& layout, const BuildOptions& opts, std::ostream& err) {
  const std::vector<std::string> flags = compile_flags(layout, opts);
  const std::string version = program_output({flags.front(), "--version"});
  if (!compiler_is_gcc(version)) return 0;
  const std::string root = pch_root(layout);
  const std::string dir = pch_dir(layout, flags, version, headers_identity(layout, opts.mpi));
  const std::string flag_set = join(flags) + "\n" + version;
  std::error_code ec;
  if (::access((dir + "/nrt/case.hpp.gch").c_str(), R_OK) != 0) {
    const std::string tmp = root + "/tmp." + std::to_string(::getpid());
    fs::remove_all(tmp, ec);
    if (std::string e = make_directories(tmp + "/nrt"); !e.empty()) {
      err << "nautc: note: no precompiled runtime header (" << e << "); builds work without it\n";
      return 0;
    }
    std::vector<std::string> cmd = flags;
    cmd.insert(cmd.end(), {"-x", "c++-header", layout.runtime_dir + "/nrt/case.hpp", "-o",
                           tmp + "/nrt/case.hpp.gch"});
    write_file_atomic(tmp + "/flags.txt", flag_set);
    const RunResult rr = run_program(cmd, tmp + "/compile.log");
    if (!rr.started || rr.exit_code != 0) {
      err << "nautc: note: could not precompile the runtime header (log: " << tmp
          << "/compile.log); builds work without it\n";
      return 0;
    }
    fs::rename(tmp, dir, ec);  // a concurrent `prepare` may have won: then keep its copy
    if (ec) fs::remove_all(tmp, ec);
  }
  // One per flag set is enough: drop this flag set's older ones (other headers; ~50 MB each).
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    if (entry.path().string() == dir || entry.path().filename().string().starts_with("tmp."))
      continue;
    const ReadResult old = read_text_file((entry.path() / "flags.txt").string());
    if (old.text && *old.text == flag_set) fs::remove_all(entry.path(), ec);
  }
  return 0;
}

int build_executable(const std::string& source, const std::string& out_path, const Layout& layout,
                     const BuildOptions& opts, std::ostream& err) {
  const std::vector<std::string> flags = compile_flags(layout, opts);
  const std::string version = program_output({flags.front(), "--version"});
  std::string archives;
  for (const auto& a : runtime_archives(layout, opts.mpi)) archives += file_identity(a) + ";";
  const std::string headers = headers_identity(layout, opts.mpi);
  const std::string key = digest({source, join(flags), version, archives, headers});
  const std::string cached_exe = cache_root() + "/" + key + "/case";
  if (::access(cached_exe.c_str(), X_OK) == 0) {
    if (opts.verbose) err << "nautc: cache hit: " << cached_exe << "\n";
    return deliver(cached_exe, out_path, err);
  }
  const std::string dir = work_dir(key, opts.verbose, err);
  if (dir.empty()) {
    err << "nautc: error: cannot create a build directory\n";
    return 3;
  }
  // The precompiled header changes how fast the compiler runs, not what it produces: not in the
  // key.
  const auto cmd = with_pch(flags, layout, version, headers, opts.verbose, err);
  if (int code = compile_in(dir, source, cmd, layout, opts, err); code != 0) return code;
  const int code = deliver(dir + "/case", out_path, err);
  if (dir.rfind("/tmp/nautc-build-", 0) == 0) {  // not a cache entry: nothing to keep
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return code;
}

}  // namespace naut::driver
