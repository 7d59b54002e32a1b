#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Resolves every name in every expression (sites and fn/pair bodies).
///
/// Needs: declare.
/// Guarantees: every NameRef / PairRef has `symbol` set, except references to fn/pair
/// parameters and pair `let`s, which keep -1 (instantiate substitutes them by name) and names
/// that were reported. A module-qualified `mod.x` written as a Member is rewritten in place to
/// NameRef{"mod.x"}. Every Call has its kind (builtin / reduction with Call::builtin, function /
/// pair with Call::target; target -1 after an arity error) or stays unresolved after an error.
/// Reported: unknown names (with "did you mean"), ambiguous unqualified module names, values
/// called as functions and functions used as values, wrong arity, a name used in an initial
/// value before its declaration, `X[i]` of a value that is not per-particle, e_y/e_z beyond the
/// dimension, clashing parameter/let names. Marks Symbol::used, ctx.function_used / pair_used.
void resolve(Context& ctx);

}  // namespace naut::sema
