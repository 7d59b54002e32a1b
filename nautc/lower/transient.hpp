#pragma once
/// Transient fields: the fields that every step assigns, at every particle, before anything
/// reads them. Their value at the start of a step is never used, so they are not part of the
/// state a step continues from (the runtime leaves them out of its in-memory backup and of the
/// last-good-state file written on a failure; a restart does not need them).
///
/// Needs: a checked Program (names resolved, pair calls instantiated) and the symbols whose
/// value before their last assignment is read (LoopProgram::history).
/// Guarantees: a field is listed only when, walking the step's equations in source order (the
/// order lowering preserves), its first access is an unconditional assignment (no `where`) of
/// an equation whose own right-hand side does not read it. Reads are counted everywhere: in
/// right-hand sides and `where` conditions, at i and at j inside pair bodies (lets, radius,
/// summand, `plus`), in reductions and in `fn` expansions; an assignment with a `where` counts
/// as a read (the other particles keep their value); a field with a history copy
/// (`corrector`, `verlet_v`) and a field the output interval reads are never transient.
/// Ascending symbol indices.
#include <vector>

#include "ast/program.hpp"

namespace naut::lower {

std::vector<int> transient_fields(const ast::Program& program, const std::vector<int>& history);

}  // namespace naut::lower
