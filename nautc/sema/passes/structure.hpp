#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Top-level structure of the case and its modules.
///
/// Needs: every module loaded (load_modules).
/// Guarantees: ctx.dim / ctx.dim_known come from the case's `dimensions` (first statement, 1–3;
/// reported otherwise, and then ctx.dim = 3, dim_known = false); items a module may not hold
/// (anything but use, const, param, fn, pair) are reported; in the case, duplicate `dimensions`,
/// `seed`, `domain`, `step`, `run`, `output` are reported, and a missing `domain`, `step`, `run`
/// or particle set; program.dimensions/domain/step/run/output/seed/particle_sets are set from the
/// case (first occurrence).
void check_structure(Context& ctx);

/// Whether a module (not the case) may hold this item.
bool allowed_in_module(const ast::Item& item);

}  // namespace naut::sema
