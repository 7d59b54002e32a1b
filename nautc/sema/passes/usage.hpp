#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Warns about what the case declares but never uses.
///
/// Needs: every other pass (Symbol::used / written, ctx.function_used / pair_used final).
/// Guarantees: a warning at the declaration of every case const, param and var that is never
/// read (a var that is only written is output, so it is not warned about), every field that
/// is neither read nor written (a field that is only written is output), every field that the
/// case's own expressions read but no equation writes while it starts at zero (no initial
/// value, or one that folds to 0) and no particle set is a snapshot (which may load it): it is
/// 0 everywhere, all run long (only in a case without errors). Not counted as reads: being listed
/// in `output … fields`, and being a whole argument of a pair or fn call (an interaction's input
/// left at zero on purpose, e.g. DEM's `om` when rotation is not integrated). A field only read
/// with a non-zero or per-particle initial value is a per-particle constant, which is fine. Every
/// case fn and pair never called is warned about too. Module symbols are never warned about;
/// implicit and built-in symbols neither.
void check_usage(Context& ctx);

}  // namespace naut::sema
