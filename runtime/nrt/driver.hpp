#pragma once
/// nrt::drive: the case executable's main loop (runtime/src/driver.cpp, compiled once), reached
/// through nrt::CaseHooks, which run.hpp implements for one generated Case.
///
/// Needs: hooks that follow the order below. Guarantees (see shared/design/executable.md):
/// flags parsed and validated (exit 1 with one message + usage), --set applied before any var is
/// initialised, initial output, dt clipped to hit every output time and the end time exactly
/// (the user's dt is untouched), one output per interval (re-evaluated after each output), the
/// last at the end; progress on stderr, the summary line on stdout; exit 0 / 1 / 2 / 130.
/// Order of hook calls: init -> setup -> create (not on --restart) -> step / output_interval.
/// Output, restart and backups work on the StateBase's array and global references.
#include <cstddef>
#include <cstdint>
#include <string>

#include "nrt/state_base.hpp"

namespace nrt {

/// The dimension-independent part of CaseInfo, as the driver needs it.
struct RunInfo {
  std::string name;
  int dim = 3;
  double end_time = 0.0;
  std::int64_t end_steps = -1;
  Format format = Format::vtk;
  std::uint64_t seed = 0;
};

class CaseHooks {
 public:
  virtual ~CaseHooks() = default;
  /// Case::init: params (through StateBase::param, so --set applies) and the vars' initial values.
  virtual void init() = 0;
  /// Case::info(globals) and the grid over its domain; returns the run's parameters.
  virtual RunInfo setup() = 0;
  /// Case::create: particle sets and the fields' initial values.
  virtual void create() = 0;
  virtual Status step() = 0;
  virtual double output_interval() = 0;
};

/// The GOMP_SPINCOUNT every case executable runs with unless the user set OMP_WAIT_POLICY or
/// GOMP_SPINCOUNT (runtime/src/omp_env.cpp says why).
extern const char* const default_spin_count;
/// First thing in main: when neither variable is set (and not under valgrind), sets
/// GOMP_SPINCOUNT=default_spin_count and executes its own file again with the same argv
/// (libgomp reads it before main); returns only when it did nothing or the exec failed.
void choose_spin_count(char** argv);

/// Runs the case: returns the process exit code.
int drive(int argc, char** argv, StateBase& state, CaseHooks& hooks);

}  // namespace nrt
