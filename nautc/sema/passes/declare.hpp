#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Declares every name.
///
/// Needs: load_modules, check_structure (ctx.dim).
/// Guarantees: the built-in Symbols exist and are in ctx.builtins (r id gid t dt pi e_x e_y e_z
/// r_ij d_ij n_ij); every const, param, var and field of every module has a Symbol (a module's
/// named "mod.x") with its ctx.info (module, declaration order), `init` and `decl` set, a field's
/// declared shape in its type; every fn and pair is in program.functions / program.pairs (with
/// ctx.function_module / pair_module); every declared name, `use`d module and particle set is
/// in its module's Scope. A name declared twice in one module, a reserved name (built-ins,
/// kernel and built-in function names, `__x`) and a `dt` that is not a var are reported, and
/// the offending declaration gets no entity. Without a case `var dt`, an implicit one exists
/// (Symbol::implicit, no init, value 0.001).
void declare(Context& ctx);

}  // namespace naut::sema
