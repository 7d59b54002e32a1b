#pragma once
/// nrt::mpi::run<Case>(argc, argv): the whole MPI executable for one Case, the MPI twin of
/// nrt::run (runtime/nrt/run.hpp). `mpiexec -n N ./case FLAGS` takes the serial executable's
/// flags, writes the same output (HDF5 collectively; VTK as one piece per rank plus CASE.pvd)
/// and exits with the same codes (shared/design/executable.md). The template part is a thin
/// adapter from the Case's static functions to nrt::mpi::drive (runtime/mpi/src/driver.cpp).
///
/// Needs: a Case as in runtime/API.md whose init/create/step take nrt::mpi::State<Case>&
/// (runtime/mpi/README.md lists the calls that change). Guarantees: MPI is initialised before
/// the state exists and finalised after it is gone; every rank returns the same exit code.
#include <string>

#include "nrt/driver.hpp"
#include "nrt/mpi/comm.hpp"
#include "nrt/mpi/driver.hpp"
#include "nrt/mpi/state.hpp"

namespace nrt::mpi {

template <class Case>
class CaseAdapter final : public Hooks {
 public:
  explicit CaseAdapter(State<Case>& s) : s_(s) {}
  void init() override { Case::init(s_); }
  RunInfo setup() override {
    const CaseInfo<Case::dim> info = Case::info(s_.g);
    s_.setup(info);
    RunInfo ri;
    ri.name = info.name;
    ri.dim = Case::dim;
    ri.end_time = info.end_time;
    ri.end_steps = info.end_steps;
    ri.format = info.format;
    ri.seed = info.seed;
    return ri;
  }
  void create() override { Case::create(s_); }
  Status step() override { return Case::step(s_); }
  double output_interval() override { return Case::output_interval(s_); }

  const Comm& comm() const override { return s_.comm(); }
  void distribute() override { s_.distribute(); }
  std::string restore(const io::Snapshot& share) override { return s_.restore(share); }
  void output_view(io::SnapshotView& v) override { s_.output_view(v); }
  std::int64_t rebalances() const override { return s_.rebalances; }

 private:
  State<Case>& s_;
};

/// The executable: `int main(int argc, char** argv) { return nrt::mpi::run<Case>(argc, argv); }`.
template <class Case>
int run(int argc, char** argv) {
  nrt::choose_spin_count(argv);  // before MPI_Init: it may execute the program again
  Session session(argc, argv);
  int rc = 0;
  {
    State<Case> state;
    CaseAdapter<Case> hooks(state);
    rc = drive(argc, argv, state, hooks);
  }
  return rc;
}

}  // namespace nrt::mpi
