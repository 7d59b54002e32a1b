#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks the domain block.
///
/// Needs: check_shapes, check_locality, fold_constants.
/// Guarantees: reported: an unknown key (with "did you mean"), a key given twice, a missing
/// cell / min / max / boundary; a cell that is not a scalar or a vector of the dimension, a min /
/// max that is not such a vector (a scalar is accepted in 1-D); when constant: a cell that is not
/// positive, min not below max, an extent smaller than one cell on some axis; boundary names
/// other than periodic / symmetric / cutoff, or a list whose length is not the dimension; a grid of
/// more cells than the runtime's cell list can index (an error) or of more than 10^8 (a warning).
/// When the cell folds, ctx.cell_size holds it per axis. Boundary names are not typed.
void check_domain(Context& ctx);

}  // namespace naut::sema
