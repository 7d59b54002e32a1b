#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Folds constants.
///
/// Needs: check_shapes, check_locality (so a const's value is known to be constant).
/// Guarantees: every const whose initial value is constant has Symbol::value; every param and
/// var whose initial value folds (params at their defaults) has its default in Symbol::value
/// (params stay run-time values for the code: `--set` overrides them). Division by zero, sqrt/log
/// of invalid numbers, singular inverse() and overflow in these values are reported at the
/// offending sub-expression.
void fold_constants(Context& ctx);

}  // namespace naut::sema
