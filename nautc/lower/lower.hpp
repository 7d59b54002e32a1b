#pragma once
/// Lowering: a checked ast::Program → the loop IR of one time step (lower/ir.hpp).
///
/// Needs: a Program for which naut::analyze returned true (names resolved, types known, pair
/// calls instantiated).
/// Guarantees, following docs/language.md:
///   - stages run the equations in source order and each equation sees the state before it:
///     pair sums and reductions an equation uses are computed before any of its writes; an
///     equation whose own pair sums read its LHS at j writes to a buffer (`Assign::buffered`);
///   - with fusion on, consecutive per-particle equations share one loop, and their pair sums
///     share one neighbour pass, only when no equation of the loop writes what a pair sum of the
///     loop reads and no pair sum reads at j what the loop writes (results are identical to the
///     unfused program, bit for bit); reductions and global equations end a loop; per-particle
///     equations before a loop's first pair sum run as a loop of their own when a later sum
///     that could otherwise join the pass reads what they write (one pass instead of two);
///   - `PairSum::guard` is set when a sum's only user has a `where` the pass can test first;
///   - an equation writing `r` ends its loop and a Rebuild stage follows it (later equations see
///     confined positions; the next pair pass sees a rebuilt cell list); `Loop::refresh` lists
///     the fields read at j whose ghost copies may be stale;
///   - `history` lists every symbol whose value before its last assignment is read
///     (`corrector(x, …)`, `verlet_v(…, a, …)`); every `rand` call site has a number;
///   - `transient` lists the fields every step assigns before reading them (lower/transient.hpp);
///   - `LoopProgram::fused` records the option (codegen shares pair lists only when fused);
///   - constructs it cannot lower (a pair call inside a pair body, a pair call in a global
///     equation outside a reduction) are reported to `diags`.
#include "diag/diagnostics.hpp"
#include "lower/ir.hpp"

namespace naut {

struct LowerOptions {
  bool fusion = true;  ///< false: one loop per equation, one pass per pair sum
};

lower::LoopProgram lower_program(const ast::Program& program, Diagnostics& diags,
                                 const LowerOptions& opts = {});

}  // namespace naut
