#pragma once
/// Semantic analysis: a parsed case → a checked ast::Program.
///
/// Needs: `program.modules[0]` parsed from the case (its file registered in `sources`).
/// Guarantees when it returns true (no errors in `diags`): every `use`d module is loaded and
/// appended to program.modules; every name is resolved (NameRef/PairRef::symbol); every Expr has
/// a known Type; every Call has its kind; fn calls carry a checked `expansion`; pair calls an
/// `instance` in program.pair_instances with its parameters substituted; every const and every
/// foldable param has a value; a default `var dt = 0.001` exists when the case declares none;
/// program.domain/step/run/output/particle_sets point into modules[0]. Each check is its own
/// pass (sema/passes/*.hpp); warnings for unused symbols and fields never written.
#include <string>
#include <vector>

#include "ast/program.hpp"
#include "diag/diagnostics.hpp"

namespace naut {

struct SemaOptions {
  std::vector<std::string> module_dirs;  ///< searched after the case's own directory (lib/)
  std::string case_dir;                  ///< directory of the case file
};

bool analyze(ast::Program& program, SourceManager& sources, Diagnostics& diags,
             const SemaOptions& opts);

}  // namespace naut
