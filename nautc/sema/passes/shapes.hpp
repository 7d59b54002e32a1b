#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Infers and checks shapes (and computes localities) of everything evaluated.
///
/// Needs: instantiate.
/// Guarantees: every Expr of every site, fn expansion and pair instance has Expr::type (shape,
/// dim, locality = the largest of its operands'; rand() and pair calls per-particle, reductions
/// global, PairRef / r_ij / d_ij / n_ij pair); Shape::unknown only where an error was reported
/// (and checks involving an unknown stay silent). Every const/param/var/field/let Symbol has its
/// type (a field's declared shape, a constant scalar initial value broadcasting to it), every
/// PairInstance its `result` (declared shape, per-particle). Reported: operator and built-in
/// shape rules (builtins.hpp), vector literals of the wrong length, components beyond the
/// dimension, non-boolean conditions, branches of different shapes, equations whose two sides
/// differ in shape, boolean params/vars/fields, a pair whose sum or plus does not have the
/// declared shape, a non-scalar `within`, kernel() without a kernel name, elem() with
/// non-constant or out-of-range indices.
void check_shapes(Context& ctx);

}  // namespace naut::sema
