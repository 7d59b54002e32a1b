#pragma once
/// Output and restart under MPI: one HDF5 file written collectively with parallel HDF5, in the
/// serial writer's layout (nrt/io.hpp, H5Series), plus its .xdmf; and the collective reader that
/// gives every rank a share of a snapshot's particles (restart on any number of ranks).
///
/// Needs: parallel HDF5 (NautMPI.cmake); every rank passes the same globals, state, time, step
/// and output index (they are replicated), and its own particles in `n`, `r`, `id`, `gid`, fields.
/// Guarantees:
///   - CASE.h5 holds /vertices_N and a group step_%06d per output with r [N,3], id [N], gid [N]
///     and fields [N] / [N,3] / [N,9] (zero-padded like the serial writer), the attributes time,
///     step, __output_index, __dim, __case, every global, __NAME per state entry, and __complete
///     written last; rows are the ranks' particles in rank order (offsets by MPI_Exscan, 64-bit),
///     written with collective hyperslab writes (H5FD_MPIO_COLLECTIVE); ranks without particles
///     select nothing and still take part; a global count of 0 skips the data writes (HDF5 fails
///     on them); the serial nrt::io::read_snapshot and every serial tool read the file;
///   - CASE.xdmf is written by rank 0 (atomically) after the .h5 is closed, listing the complete
///     groups, in the serial writer's form;
///   - every call is collective and returns the same result on every rank (an error seen by one
///     rank is reported by all, naming that rank).
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "nrt/io.hpp"
#include "nrt/mpi/comm.hpp"

namespace nrt::mpi {

class H5Series {
 public:
  /// Collective: creates `h5_path` (or keeps it with `keep_existing`, for a restart: appends then
  /// replace groups from their output index on).
  std::optional<io::Error> open(const Comm& c, const std::string& h5_path,
                                bool keep_existing = false);
  /// Collective: writes this rank's particles of one output step and rewrites the .xdmf.
  std::optional<io::Error> append(const io::SnapshotView& local);
  const std::string& path() const { return path_; }

 private:
  Comm comm_{};
  std::string path_;
  std::map<std::int64_t, std::string> grids_;  // rank 0: output index -> <Grid> of the .xdmf
};

/// VTK output under MPI: every rank writes its particles with the serial writer (nrt::io::
/// write_vtk, atomic) to DIR/step_NNNNNN.pRRRR.vtk (every rank, also with no particles: each
/// piece carries the time, step, globals and state); then rank 0 rewrites DIR/CASE.pvd with one
/// <DataSet timestep part file> per rank and output, which ParaView opens as one multi-block
/// dataset per time. Every call is collective and returns the same result on every rank.
class VtkSeries {
 public:
  /// Collective: creates `dir`; on a restart rank 0 keeps the .pvd entries of outputs before
  /// `first_index` (serial or MPI ones, whatever their part count).
  std::optional<io::Error> open(const Comm& c, const std::string& dir, const std::string& name,
                                bool binary, bool restart, std::int64_t first_index);
  /// Collective: this rank's piece of one output, then the .pvd. `file` names the pieces
  /// ("DIR/step_000003.p*.vtk").
  std::optional<io::Error> append(const io::SnapshotView& local, std::string& file);
  /// "step_000003.p0001.vtk"
  static std::string piece_name(std::int64_t output_index, int rank);

 private:
  struct Entry {
    double time = 0.0;
    int part = 0;
    std::string file;
    std::int64_t index = 0;
  };
  void load_pvd(std::int64_t first_index);
  Comm comm_{};
  std::string dir_, name_;
  bool binary_ = false;
  std::vector<Entry> entries_;  // rank 0
};

/// Collective restart input that is not HDF5: "DIR/step_000003.vtk" names either one serial file
/// (every rank reads it and keeps particles [N*k/P, N*(k+1)/P)) or, when that file does not exist,
/// the pieces step_000003.pRRRR.vtk of an MPI run on any rank count (rank k reads pieces k, k+P,
/// ...; particles are redistributed by the caller). The error is the same on every rank.
std::variant<io::Snapshot, io::Error> read_vtk_share(const Comm& c, const std::string& path);

/// Collective: rank k of P gets particles [N*k/P, N*(k+1)/P) of the snapshot (plus all its
/// metadata): "file.h5" (the last complete group) or "file.h5:step_000010". Any rank count.
std::variant<io::Snapshot, io::Error> read_h5_share(const Comm& c, const std::string& spec);

}  // namespace nrt::mpi
