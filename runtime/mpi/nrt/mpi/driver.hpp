#pragma once
/// nrt::mpi::drive: the MPI time loop (runtime/mpi/src/driver.cpp, compiled once into nrt_mpi),
/// reached through nrt::mpi::Hooks, which run.hpp implements for one Case.
///
/// Needs: MPI initialised (nrt::mpi::Session); every rank calls drive with the same argv.
/// Guarantees (the serial nrt::drive's, shared/design/executable.md, plus):
///   - flags parsed with libnrt's parser on every rank; usage, progress and the summary printed
///     by rank 0 only (the summary counts every rank's particles);
///   - set-up: init -> setup -> create (or --restart: the HDF5 file read collectively, each rank
///     a share, any rank count; a .vtk file read whole by every rank, each keeping a share) ->
///     distribute -> collective initial finite check -> output 0;
///   - dt: the minimum of the ranks' user dt (the same everywhere when it is computed from
///     globals), clipped to the output / end times as serially;
///   - output: hdf5 -> one CASE.h5 written collectively + CASE.xdmf; vtk / vtk-binary -> one
///     legacy file per rank and output, step_NNNNNN.pRRRR.vtk (written by the serial writer on
///     that rank's particles), and CASE.pvd listing them with part = rank (ParaView: one
///     multi-block dataset per time);
///   - a numerical failure anywhere (collective checks) stops every rank at the same step; the
///     state at the start of that step is restored (backups are taken at the same steps on every
///     rank) and written; the message is printed once: "PROGRAM: error: rank R: ..."; exit 2;
///   - SIGINT / SIGTERM on any rank: every rank stops after the current step, writes, exit 130;
///   - an error seen by some ranks (a bad file, an unwritable directory) is printed once, naming
///     the lowest such rank, and every rank exits 1.
#include <cstdint>
#include <string>

#include "nrt/driver.hpp"
#include "nrt/io.hpp"
#include "nrt/mpi/comm.hpp"

namespace nrt::mpi {

/// nrt::CaseHooks plus the collective calls of nrt::mpi::State the driver needs.
class Hooks : public CaseHooks {
 public:
  virtual const Comm& comm() const = 0;
  /// Every particle to the rank owning its cell (after create, restart or a backup's load).
  virtual void distribute() = 0;
  /// --restart from this rank's share of a snapshot: error message or "" (collective).
  virtual std::string restore(const io::Snapshot& share) = 0;
  /// The output view of this rank's particles and the globals.
  virtual void output_view(io::SnapshotView& v) = 0;
  virtual std::int64_t rebalances() const = 0;
};

/// Runs the case on every rank of hooks.comm(): returns the exit code (the same on every rank).
int drive(int argc, char** argv, StateBase& state, Hooks& hooks);

}  // namespace nrt::mpi
