#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks pair interaction radii against the cell size.
///
/// Needs: instantiate, check_shapes, check_domain (ctx.cell_size).
/// Guarantees: a constant `within` radius that is not positive, or larger than the smallest
/// cell size, is reported at the radius (with a note at the call). Radii that depend on params
/// or particles are left to the run-time set-up check.
void check_radius(Context& ctx);

}  // namespace naut::sema
