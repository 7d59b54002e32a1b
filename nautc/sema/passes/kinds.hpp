#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks what equations assign.
///
/// Needs: declare.
/// Guarantees: ctx.equation_lhs[k] is the Symbol the k-th step equation assigns: a field, a var
/// (dt included) or r (then Symbol::written is set), else -1 after an error: an unknown name
/// (with "did you mean"), or a const, param, t, id, gid, pi, e_x…, kernel name or module
/// symbol, which cannot be assigned. Duplicate equation names are reported.
void check_kinds(Context& ctx);

}  // namespace naut::sema
