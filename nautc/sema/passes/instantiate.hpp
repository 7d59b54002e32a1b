#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Instantiates fn and pair calls in everything that is evaluated (the sites).
///
/// Needs: resolve.
/// Guarantees:
/// - Every fn call with a target gets Call::expansion: a clone of the fn body in which each
///   parameter is replaced by a clone of its argument (`X[j]` of a parameter: the argument with
///   every per-particle leaf turned into PairRef at j), itself instantiated. A fn call's own
///   Call::args are left as written (not instantiated, not typed): the expansion holds the
///   evaluated copies. A recursive call is reported and gets no expansion.
/// - Every pair call with a target outside pair bodies gets a PairInstance (Call::instance):
///   lets become Symbols of kind let (Symbol::init = the instance's let value), and within /
///   lets / sum with parameters substituted: `X[i]`/`X[j]` of a parameter → its argument with
///   each field, r, id, gid leaf turned into PairRef at that side (a leaf that already depends on
///   the pair or on the other side is reported); `X` alone → the argument as is, recorded in
///   ctx.param_origins (the locality pass requires it to be global). In `plus`, `X` and `X[i]`
///   → the argument as written, `F[i]` of a field → NameRef F: plus is plain per-particle code.
///   The instance's parts are instantiated in turn.
/// - Reported: a pair call inside a pair body (or its plus), and pair arguments that contain
///   rand(), a reduction, a pair call or an integrator (including through fn expansions).
void instantiate(Context& ctx);

}  // namespace naut::sema
