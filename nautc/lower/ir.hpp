#pragma once
/// The loop IR: what one time step does, as a flat sequence of stages the code generator turns
/// into loops. Expressions are not copied: stages point at the checked AST (Program keeps them
/// alive); the side tables map hoisted calls (pair sums, reductions, rand) to their storage.
///
/// Stages of one step, in order:
///   Loop       — one parallel loop over the real particles. A `plain` loop only evaluates
///                equations at i; a `cells` loop first accumulates pair sums over the cell-list
///                neighbours of i (ghosts included), an `all_pairs` loop over every other real
///                particle; then it applies its equations (the "tail") at i, in order.
///   Reduce     — a deterministic reduction over all particles into a step-local global.
///   GlobalSet  — a `var`/`dt` equation.
///   Rebuild    — follows every loop that writes `r`: the particles are confined at once
///                (wrap/reflect/remove) and the cell list is marked stale, so it is rebuilt
///                before the next pair pass (this step's or the next one's).
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "ast/program.hpp"

namespace naut::lower {

/// What an equation assigns.
enum class TargetKind : std::uint8_t { field, position, var, dt };

/// One equation, applied per particle (in a Loop) or globally (GlobalSet).
struct Assign {
  const ast::Equation* eq = nullptr;
  int index = 0;      ///< position in the step (0-based)
  std::string label;  ///< the equation's name, else "line N"
  TargetKind kind = TargetKind::field;
  int symbol = -1;        ///< Program::symbols index of the LHS
  Type type;              ///< the LHS type
  bool buffered = false;  ///< written to a buffer, swapped in after the loop (read at j in it)
  bool history = false;   ///< the old value goes to the history array first
};

/// One pair sum accumulated in a neighbour loop.
struct PairSum {
  int id = 0;         ///< unique in the program: s<id>
  int instance = -1;  ///< Program::pair_instances index
  const ast::Call* call = nullptr;
  Type type;            ///< the sum's value type (shape of the summand)
  bool stored = false;  ///< kept in a scratch array (read by a later stage)
  /// When set, this sum is needed only at particles where this per-particle condition holds:
  /// its one user is an equation with this `where`, the sum is not stored, and the condition
  /// uses no pair sum and reads nothing its loop writes. The code generator may leave the sum
  /// out of the neighbour loop at the other particles (results unchanged, bit for bit).
  const ast::Expr* guard = nullptr;
};

enum class LoopKind : std::uint8_t { plain, cells, all_pairs };

struct Loop {
  LoopKind kind = LoopKind::plain;
  std::vector<PairSum> sums;
  std::vector<Assign> body;
  std::vector<int> refresh;     ///< fields read at j whose ghosts must be refreshed first
  std::vector<int> reads_at_j;  ///< every per-particle symbol read at j (r included)
  /// When set, the loop's sums are needed only at particles where this per-particle condition
  /// holds: every equation of the loop that uses a sum has this `where` (the same expression),
  /// no sum is stored, the condition uses no pair sum and reads nothing the loop writes. The
  /// code generator may then skip the neighbour loop at the other particles (their sums are
  /// never read), which leaves the results at every particle unchanged, bit for bit.
  const ast::Expr* guard = nullptr;
};

struct Reduce {
  int id = 0;  ///< unique: red<id>
  const ast::Call* call = nullptr;
  std::string op;  ///< sum, mean, max, min
  Type type;
};

struct GlobalSet {
  Assign assign;
};

struct Rebuild {};

using Stage = std::variant<Loop, Reduce, GlobalSet, Rebuild>;

/// Where a hoisted pair call lives.
struct SumRef {
  int id = -1;
  bool stored = false;
};

struct LoopProgram {
  const ast::Program* program = nullptr;
  std::vector<Stage> stages;
  std::vector<int> history;  ///< symbols (fields or vars) that need a history copy
  /// Fields every step assigns at every particle before anything reads them: not part of the
  /// state (lower/transient.hpp; the runtime's FieldTraits::transient).
  std::vector<int> transient;
  std::map<const ast::Call*, SumRef> sums;
  std::map<const ast::Call*, int> reductions;
  std::map<const ast::Call*, int> rand_sites;  ///< every rand call site, numbered from 0
  bool writes_r = false;
  bool writes_dt = false;
  bool has_pairs = false;  ///< some stage is a cells loop (the case needs neighbours)
  bool fused = true;       ///< lowered with fusion (false: the one-pass-per-sum reference form)
  int r_symbol = -1;       ///< Program::symbols index of `r` (-1 when sema has none)
};

}  // namespace naut::lower
