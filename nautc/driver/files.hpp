#pragma once
/// File-system helpers of the driver: robust reads, atomic writes, copies, hashing, and where
/// nautc's own files are (relative to the running binary, never to the source tree).
///
/// Guarantees: nothing here throws; failures come back as a message naming the path and the
/// system's reason (`cannot read 'x.ntl': No such file or directory`).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace naut::driver {

/// The whole file, or an error message "cannot read 'PATH': REASON".
struct ReadResult {
  std::optional<std::string> text;
  std::string error;
};
ReadResult read_text_file(const std::string& path);

/// Writes `bytes` to PATH.tmp.<pid> and renames it over PATH. Returns an error message or "".
std::string write_file_atomic(const std::string& path, std::string_view bytes);

/// Copies a file (keeping its permission bits) via a temporary and a rename. Error or "".
std::string copy_file_atomic(const std::string& from, const std::string& to);

/// mkdir -p. Error or "".
std::string make_directories(const std::string& dir);

/// A 128-bit FNV-1a style digest of the parts (each length-prefixed), as 32 hex digits.
std::string digest(const std::vector<std::string_view>& parts);

/// Where nautc's runtime, library and libnrt.a are: `<bin dir>/../share/nauticle/{runtime,lib}`
/// and `<bin dir>/../lib/libnrt.a` (the MPI flavour: `<bin dir>/../lib/mpi/`, or
/// `$NAUTC_MPI_LIB_DIR`: an MPI build's lib/mpi beside a nautc of the same source), found from
/// /proc/self/exe.
struct Layout {
  std::string bin_dir;
  std::string runtime_dir;  ///< contains nrt/*.hpp, src/*.cpp, CMakeLists.txt
  std::string lib_dir;      ///< the .ntl scheme library
  std::string libnrt;       ///< the runtime archive
  std::string mpi_lib_dir;  ///< the MPI flavour's libnrt.a (parallel HDF5) and libnrt_mpi.a
};
Layout find_layout();

/// `$XDG_CACHE_HOME/nauticle`, else `$HOME/.cache/nauticle`, else a directory under /tmp.
std::string cache_root();

/// The directory part of a path ("" → "."), the file name without its extension.
std::string parent_dir(const std::string& path);
std::string file_stem(const std::string& path);

/// Every regular file under `dir` (recursively), as paths relative to it, sorted.
std::vector<std::string> list_files(const std::string& dir);

}  // namespace naut::driver
