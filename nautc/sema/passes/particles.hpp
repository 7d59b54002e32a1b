#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks the particle sets.
///
/// Needs: check_shapes, check_locality, fold_constants.
/// Guarantees: reported: lattice arguments other than origin / size / spacing (with "did you
/// mean"), given twice or missing; an origin or size that is not a vector of the dimension, a
/// spacing that is not a scalar or such a vector; when constant: a spacing that is not positive
/// or a size that is negative (a lattice with no particles along an axis is a warning); an
/// empty file / snapshot path; a gid that is not a non-negative integer.
void check_particles(Context& ctx);

}  // namespace naut::sema
