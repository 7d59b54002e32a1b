#pragma once
/// nrt::io — output writers and input readers of a case executable (compiled once into libnrt.a).
///
/// Needs: plain arrays of doubles (no dimension templates); a field in D dimensions is passed and
/// returned unpadded: a scalar has 1 double per particle, a vector D, a matrix D*D (row-major).
/// Guarantees:
///   - writers never throw and never leave a partial file: they write PATH.tmp.<pid>, fsync, rename
///     over PATH and fsync the directory; on failure they remove the temporary and return an Error
///     (earlier files stay intact);
///   - readers never throw or crash on malformed input: they return an Error whose message names
///     the file and, for text, the line ("points.xyz:12: expected a number, found 'abc'"), or the
///     byte offset inside binary data ("s.vtk: byte 180: non-finite value in array 'POINTS'");
///   - write -> read is exact to the bit for VTK ASCII (shortest round-trip decimal form, which is
///     as exact as %.17g and shorter), VTK binary and HDF5, in 1, 2 and 3 dimensions.
///
/// Names (checked by every writer; an Error names the offender): field, global and state names
/// are [A-Za-z0-9_.]+ and do not start with `__`; fields may not be called r, id or gid, globals
/// not time or step, state entries not dim or output_index; no name twice. In the files, state
/// entries carry a `__` prefix (next to the metadata `__dim`, `__output_index`) and come back,
/// prefix stripped, in Snapshot::state.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace nrt::io {

/// One error, ready to print: names the file (and line or byte offset where one applies).
struct Error {
  std::string message;
};

/// A non-owning per-particle array. `components` is the VTK kind: 1 (scalar), 3 (vector) or
/// 9 (matrix); `dim_components` is what `data` holds per particle: 1, D or D*D (row-major).
/// Writers pad vectors to 3 and matrices to 9 (row-major 3x3, zeros outside the DxD block).
struct ArrayView {
  std::string_view name;
  int components = 1;
  int dim_components = 1;
  const double* data = nullptr;  // n * dim_components doubles
};

/// The owning version of ArrayView (what readers return): data holds n * dim_components doubles.
struct Array {
  std::string name;
  int components = 1;
  int dim_components = 1;
  std::vector<double> data;
  ArrayView view() const { return {name, components, dim_components, data.data()}; }
};

/// A global value (var, param, dt, or a runtime-state entry): value[0..components) is meaningful,
/// components is 1 for a scalar, D for a vector, D*D for a matrix (row-major); the rest is zero.
struct Global {
  std::string name;
  int components = 1;
  std::array<double, 9> value{};
};

/// One output step, as a writer receives it. All pointers refer to at least `n` particles.
struct SnapshotView {
  std::string_view case_name;
  int dim = 3;  // 1, 2 or 3
  double time = 0;
  std::int64_t step = 0;          // time-step counter
  std::int64_t output_index = 0;  // number of the output: step_%06d
  std::size_t n = 0;              // particles (real ones only)
  const double* r = nullptr;      // n * dim
  const std::int64_t* id = nullptr;
  const std::int32_t* gid = nullptr;
  std::vector<ArrayView> fields;  // every per-particle field except r, id, gid
  std::vector<Global> globals;    // every var/param and dt (user-visible)
  std::vector<Global> state;      // runtime state for restart (next output time, user dt, rng...)
};

/// One output step, owning (what readers return).
struct Snapshot {
  std::string case_name;
  int dim = 3;
  double time = 0;
  std::int64_t step = 0;
  std::int64_t output_index = 0;
  std::size_t n = 0;
  std::vector<double> r;  // n * dim
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> gid;
  std::vector<Array> fields;
  std::vector<Global> globals;
  std::vector<Global> state;  // names without the `__` prefix

  /// A view of this snapshot (valid while it lives and is not modified).
  SnapshotView view() const;
  const Array* find_field(std::string_view name) const;
  const Global* find_global(std::string_view name) const;
  const Global* find_state(std::string_view name) const;
};

/// "step_000010" for index 10 (+ `extension`, e.g. ".vtk"): the one naming rule for outputs.
std::string step_name(std::int64_t output_index, std::string_view extension = {});

/// mkdir -p; Error "cannot create output directory 'x': Permission denied" on failure.
std::optional<Error> ensure_directory(const std::string& dir);

/// Removes the `NAME.tmp.PID` files in `dir` left by a process that no longer runs (a run
/// killed while writing); files of a live process are kept. Returns how many were removed.
int remove_stale_temporaries(const std::string& dir);

/// Writes `bytes` to `path` atomically (PATH.tmp.<pid>, fsync, rename, fsync of the directory).
std::optional<Error> write_file_atomic(const std::string& path, std::string_view bytes);

/// Legacy VTK 4.2 POLYDATA (title "nauticle case NAME"): dataset FIELD data with time (double),
/// step (vtktypeint64), __dim (int), __output_index (vtktypeint64), every global (components x 1
/// double) and every state entry as __NAME; POINTS double (z=0 padded), one VERTEX per point;
/// POINT_DATA as FIELD arrays: id (vtktypeint64), gid (int), every field (double, vectors padded to
/// 3 components, matrices to 9 row-major). ASCII or BINARY (big-endian). Atomic.
std::optional<Error> write_vtk(const std::string& path, const SnapshotView& snapshot, bool binary);

/// A ParaView collection: entries are (time, file name relative to the .pvd). Atomic rewrite.
std::optional<Error> write_pvd(const std::string& path,
                               const std::vector<std::pair<double, std::string>>& entries);
/// One entry of a collection whose times have several pieces (the MPI executable: one per rank).
struct PvdEntry {
  double time = 0.0;
  int part = 0;      ///< the piece number (`part`); ParaView shows a time's parts as one dataset
  std::string file;  ///< relative to the .pvd
};
std::optional<Error> write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

/// An HDF5 series: CASE.h5 with a group per output ("step_000000": datasets r (n x 3, padded), id
/// (int64), gid (int32), each field (n, n x 3 or n x 9, padded); attributes time, step,
/// __output_index, __dim, __case, one per global, __NAME per state entry, and __complete written
/// last) plus /vertices_N (0..N-1, the polyvertex connectivity), and CASE.xdmf beside it (XDMF 3
/// temporal collection, rewritten atomically after each append, listing only complete groups).
/// The .h5 is closed between appends (open, write, close, fsync); a kill -9 during an append can
/// leave an incomplete group (ignored) or, at worst, damage the .h5 (HDF5 1.10 has no journal),
/// never the .xdmf. See io_hdf5.cpp.
class H5Series {
 public:
  H5Series() = default;
  H5Series(const H5Series&) = delete;
  H5Series& operator=(const H5Series&) = delete;
  H5Series(H5Series&&) noexcept = default;
  H5Series& operator=(H5Series&&) noexcept = default;
  ~H5Series() = default;

  /// `h5_path` ends in .h5; the .xdmf is the same path with .xdmf. With `keep_existing` (restart)
  /// an existing file is kept and appends replace groups from their output index on; otherwise the
  /// file is created anew (truncating an old one).
  std::optional<Error> open(const std::string& h5_path, bool keep_existing = false);
  /// Writes one output step and rewrites the .xdmf. Error if not open or on any HDF5 failure.
  std::optional<Error> append(const SnapshotView& snapshot);
  /// Forgets the series (the file is already closed and flushed after every append).
  void close();
  bool is_open() const { return !path_.empty(); }

 private:
  std::string path_;
  std::map<std::int64_t, std::string> grids_;  // output index -> its <Grid> in the .xdmf
};

/// Reads one of our snapshots back: .vtk (ASCII or binary) or .h5; for .h5, "file.h5:step_000010"
/// picks a group, plain "file.h5" the last complete one. Exact to the bit. Located Error on
/// anything malformed (non-finite or out-of-range numbers included). Also reads foreign legacy
/// POLYDATA (VTK 3.0-5.1, float or double, SCALARS/VECTORS/TENSORS or FIELD point data): missing
/// metadata defaults to dim 3, time 0, step 0, id 0..n-1, gid 0; arrays named `r` are skipped.
std::variant<Snapshot, Error> read_snapshot(const std::string& path);

/// Points from a text file: one point a line, whitespace-separated columns, `#` starts a comment,
/// blank lines skipped, CR LF accepted; every line has exactly `dim` or exactly 3 columns (the same
/// in the whole file; the first `dim` are used). A file without points is an Error.
struct Points {
  std::vector<double> xyz;  // n * dim
  std::size_t n = 0;
};
std::variant<Points, Error> read_points(const std::string& path, int dim);

}  // namespace nrt::io
