#pragma once
/// Internals shared by the io_*.cpp files (not part of the runtime's interface).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "nrt/io.hpp"

namespace nrt::io::detail {

/// strerror(err) without the thread-safety problems of strerror.
std::string errno_text(int err);

/// Checks what every writer needs: dim in 1..3, pointers for n > 0, names valid and unique,
/// components consistent with dim. `path` is used in the message.
std::optional<Error> check_snapshot(const SnapshotView& s, std::string_view path);

/// Whole file contents; Error "cannot open 'x': No such file or directory", "... Is a directory".
std::variant<std::string, Error> read_whole_file(const std::string& path);

/// Error unless `path` is an existing regular file we can open: the same messages as
/// read_whole_file.
std::optional<Error> check_readable(const std::string& path);

/// A file written atomically: data goes to PATH.tmp.<pid> through a buffer; commit() fsyncs and
/// renames it over PATH; destroying it uncommitted removes the temporary.
class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  std::optional<Error> open(const std::string& path);
  void write(std::string_view bytes);
  std::string& buffer() { return buffer_; }  // append freely; flushed by maybe_flush/commit
  void maybe_flush();
  std::optional<Error> commit();

 private:
  bool flush();
  std::string path_, tmp_;
  std::string buffer_;
  int fd_ = -1;
  int error_ = 0;
};

/// Fsyncs the directory that holds `path` (so a rename survives a power loss); best effort.
void sync_parent_directory(const std::string& path);

/// Fsyncs an existing file by path; returns errno or 0.
int sync_file(const std::string& path);

/// Parses a whole token as a double (locale independent, leading '+' allowed); nullopt if it is
/// not a number; sets `out_of_range` for literals beyond double's range.
std::optional<double> parse_double(std::string_view token, bool& out_of_range);

/// A token shown in a message: at most 40 characters, non-printable bytes as '?'.
std::string printable(std::string_view token);

/// Formats a double so that reading it back gives the same bits (shortest round-trip form).
void append_double(std::string& out, double v);

/// Big-endian helpers for binary VTK.
void append_be64(std::string& out, std::uint64_t v);
void append_be32(std::string& out, std::uint32_t v);
std::uint64_t load_be(const char* p, int bytes);

/// The VTK reader (io_vtk_read.cpp) and the HDF5 reader (io_hdf5_read.cpp).
std::variant<Snapshot, Error> read_vtk(const std::string& path, std::string_view bytes);
std::variant<Snapshot, Error> read_h5(const std::string& path, const std::string& group);

/// Components stored per particle for a kind (1, 3 or 9) in `dim` dimensions: 1, dim or dim*dim.
inline int dim_components_of(int components, int dim) {
  return components == 1 ? 1 : components == 3 ? dim : dim * dim;
}

/// Copies `dim_components` doubles of one tuple into `padded` (3 or 9 wide) with zeros elsewhere.
void pad_tuple(const double* in, int components, int dim, double* padded);
/// The inverse: keeps the dim (or dim x dim) block of a padded tuple.
void unpad_tuple(const double* padded, int components, int dim, double* out);

/// How long the child that checks an .h5 file may read one of `file_bytes` (io_read.cpp).
long child_read_bound_ms(std::uintmax_t file_bytes);
/// Runs `work` (true: the file read, false: a clean Error the real read will give again) in a
/// forked child killed by SIGALRM after `bound_ms`; nullopt if it finished either way, else an
/// Error naming `path` and how the child ended (io_read.cpp;
/// tests/reliability/child_read_test.cpp).
std::optional<Error> run_read_in_child(const std::string& path, const std::function<bool()>& work,
                                       long bound_ms);

}  // namespace nrt::io::detail
