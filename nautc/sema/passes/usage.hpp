#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Warns about what the case declares but never uses.
///
/// Needs: every other pass (Symbol::used / written, ctx.function_used / pair_used final).
/// Guarantees: a warning at the declaration of every case const, param and var that is never
/// read (a var that is only written is output, so it is not warned about), every field that
/// is neither read nor written (a field that is only written is output; one that is only read
/// keeps its initial value, which is fine), and every case fn and pair never called. Module
/// symbols are never warned about; implicit and built-in symbols neither.
void check_usage(Context& ctx);

}  // namespace naut::sema
