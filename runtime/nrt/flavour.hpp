#pragma once
/// The runtime flavour one generated source builds against, chosen when it is compiled:
///   default         the single-process runtime: nrt::State, nrt::run
///   -DNRT_MPI       the MPI layer (runtime/mpi, `nautc --mpi`): nrt::mpi::State, nrt::mpi::run
/// Generated code spells the state `nrt::CaseState<Case>` and its main `nrt::run_case<Case>`,
/// and calls reductions and `agree_bad` as members of the state, so the same C++ serves both
/// (the MPI flavour also needs -I runtime/mpi, parallel HDF5, libnrt_mpi.a and MPI).
///
/// Needs: nrt/state.hpp and nrt/run.hpp (the MPI flavour: nrt/mpi/run.hpp) on the include path.
/// Guarantees: exactly one flavour per translation unit; `NRT_FLAVOUR_MPI` is 1 in the MPI one.
#include "nrt/run.hpp"
#include "nrt/state.hpp"

#ifdef NRT_MPI
#include "nrt/mpi/run.hpp"
#define NRT_FLAVOUR_MPI 1
namespace nrt {
template <class Case>
using CaseState = mpi::State<Case>;
template <class Case>
int run_case(int argc, char** argv) {
  return mpi::run<Case>(argc, argv);
}
}  // namespace nrt
#else
#define NRT_FLAVOUR_MPI 0
namespace nrt {
template <class Case>
using CaseState = State<Case>;
template <class Case>
int run_case(int argc, char** argv) {
  return run<Case>(argc, argv);
}
}  // namespace nrt
#endif
