#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks `run`, `output` and `seed`.
///
/// Needs: check_shapes, check_locality, fold_constants.
/// Guarantees: reported: a run end or output interval that is not a scalar; when constant, an
/// end time or interval that is not positive and a step count that is not a positive integer;
/// an unknown output format (vtk, vtk_binary, hdf5, none; with "did you mean"); output fields
/// that are unknown, not fields, or listed twice (listed fields count as used); a seed that is
/// not a non-negative integer.
void check_run_output(Context& ctx);

}  // namespace naut::sema
