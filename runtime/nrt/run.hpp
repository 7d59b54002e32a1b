#pragma once
/// nrt::run<Case>(argc, argv): the whole executable for one generated Case. The template part is
/// only a thin adapter from the Case's static functions to nrt::drive (runtime/src/driver.cpp),
/// which holds the time loop, output, restart, backups and messages, compiled once in libnrt.
///
/// Needs: a Case as in runtime/API.md. Guarantees: see driver.hpp and executable.md.
#include "nrt/driver.hpp"
#include "nrt/state.hpp"

namespace nrt {

template <class Case>
class CaseAdapter final : public CaseHooks {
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

 private:
  State<Case>& s_;
};

/// The executable: `int main(int argc, char** argv) { return nrt::run<Case>(argc, argv); }`.
template <class Case>
int run(int argc, char** argv) {
  State<Case> state;
  CaseAdapter<Case> hooks(state);
  return drive(argc, argv, state, hooks);
}

}  // namespace nrt
