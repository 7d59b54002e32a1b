#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Loads every `use`d module, transitively.
///
/// Needs: program.modules[0] (the case) parsed, its file registered in ctx.sources.
/// Guarantees: each module NAME is read from `opts.case_dir/NAME.ntl`, else the first
/// `opts.module_dirs[k]/NAME.ntl` that exists, parsed once and appended to program.modules in
/// load order (its Module::name is NAME, its file registered under that path); ctx.scopes has
/// one Scope per module (the case's named ""), with `uses` listing the modules each one uses.
/// A module that cannot be found (the error names every path tried), a cycle of `use`s and a
/// `use` of a module already used in the same file are reported at the `use`.
void load_modules(Context& ctx);

}  // namespace naut::sema
