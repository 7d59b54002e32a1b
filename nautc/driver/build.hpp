#pragma once
/// Building a case executable from generated C++ with the system compiler, through a cache.
///
/// Needs: the generated source and the installation layout (runtime headers, libnrt.a).
/// Guarantees: the compiler is `$CXX`, else `c++`; the cache lives under cache_root() and is keyed
/// by the source, the flags (so --mpi too), the compiler's `--version` text and the identity of
/// the runtime archives and headers (with --mpi also runtime/mpi's), so an unchanged case does not
/// run the compiler again (the cached executable is copied). Compiler output never reaches the
/// user: a failure is reported as `nautc: internal compiler error: the generated C++ did not
/// compile; log saved to PATH` (exit code 3). Returns the process exit code: 0 ok, 1 user error
/// (cannot write the output), 3 internal error.
#include <iosfwd>
#include <string>
#include <vector>

#include "driver/files.hpp"

namespace naut::driver {

struct BuildOptions {
  std::string opt = "3";  ///< -O level: 0 1 2 3 s fast g
  bool native = true;     ///< -march=native
  bool debug = false;     ///< -g (and -O0 unless an --opt was given)
  bool opt_given = false;
  bool verbose = false;  ///< say on stderr whether the cache hit and what ran
  /// --mpi: the MPI flavour (-DNRT_MPI, runtime/mpi, parallel HDF5, Open MPI, lib/mpi/*.a)
  bool mpi = false;
};

/// The libraries a build links, in order (the MPI flavour: lib/mpi/libnrt_mpi.a, lib/mpi/libnrt.a).
std::vector<std::string> runtime_archives(const Layout& layout, bool mpi);

/// `source` with the optional runtime headers it needs and the code generator does not include:
/// nrt/linalg.hpp (Eigen) when it calls nrt::eigvals(), inserted after nrt/case.hpp (which stays
/// the first #include, for the precompiled header). Other sources are returned unchanged (they
/// never pay for Eigen).
std::string with_optional_headers(std::string source);

/// The compiler command (without source and output): what the cache key is made of.
std::vector<std::string> compile_flags(const Layout& layout, const BuildOptions& opts);

/// The precompiled runtime header (nrt/case.hpp.gch) for exactly these flags, compiler `--version`
/// text and runtime headers: LIB/pch/<digest>/ beside libnrt.a. A header edit, another compiler
/// or other flags give another directory, so a stale one is never used.
std::string pch_dir(const Layout& layout, const std::vector<std::string>& flags,
                    const std::string& version, const std::string& headers);

/// `nautc prepare [--opt L] [--no-native]` (the build and `cmake --install` run it for the
/// defaults, -O3 -march=native; the tests' CMake also for their `--no-native --opt 1`):
/// precompiles nrt/case.hpp for the flags of `opts` with GCC into pch_dir (with a flags.txt), and
/// removes that flag set's older versions. Builds with exactly those flags then skip parsing the
/// runtime headers (about a quarter of a first build); any other build compiles as before. Never
/// fails: a compiler that cannot precompile only costs that time (a note on `err`). Returns 0.
int prepare_pch(const Layout& layout, const BuildOptions& opts, std::ostream& err);

int build_executable(const std::string& source, const std::string& out_path, const Layout& layout,
                     const BuildOptions& opts, std::ostream& err);

}  // namespace naut::driver
