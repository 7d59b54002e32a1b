#pragma once
/// Semantic analysis: a parsed case → a checked ast::Program.
///
/// Needs: `program.modules[0]` parsed from the case (its file registered in `sources`); run it only
/// on a case that parsed without errors (a dropped statement causes follow-on errors).
/// Guarantees when it returns true (no errors in `diags`):
/// - every `use`d module is loaded and appended to program.modules (load order);
///   program.domain/step/run/output/seed/particle_sets point into modules[0]; program.dimensions
///   is 1, 2 or 3 and every vector/matrix Type has that dim;
/// - every evaluated expression (symbol initial values, equations and their `where`, domain
///   values except `boundary`, lattice arguments, gid, seed, run, output interval, every fn
///   expansion and every pair instance) has a known Type; every NameRef/PairRef in it has its
///   symbol; every Call its kind: builtin/reduction with Call::builtin (canonical names:
///   sema/builtins.hpp), function with a typed Call::expansion (lower the expansion; the call's
///   own args are left as written and untyped), pair with Call::instance;
///   kernel()/kernel_deriv()'s first argument is a NameRef to a SymbolKind::kernel symbol;
/// - pair instances (program.pair_instances): lets, within and sum refer to per-particle values
///   only as PairRef at i or j (fields, r, id, gid — also at i), otherwise to globals, lets and
///   r_ij/d_ij/n_ij by NameRef; `plus` is plain per-particle code at i (NameRefs, no PairRef);
///   PairInstance::result is the declared shape, per-particle; pair calls occur only in step
///   equations (never nested, never in pair arguments); reductions only in step equations and
///   never inside pair interactions; rand() only in field initial values and step equations;
///   integrators only in step equation right sides;
/// - every const has Symbol::value, params and vars whose initial value folds hold it (params
///   stay run-time values: `--set` overrides them); a var equation's right side and condition
///   are global; `var dt` exists (implicit: no init, value 0.001).
/// Each check is its own pass (sema/passes/*.hpp); warnings for unused declarations. The
/// diagnostics sema reports are handed to `diags` at the end, ordered by position.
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
