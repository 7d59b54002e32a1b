#pragma once
#include "sema/context.hpp"

namespace naut::sema {

/// Checks where values live (constant < param < global < per-particle < pair).
///
/// Needs: check_shapes.
/// Guarantees: reported (each at the offending sub-expression):
/// - a const that is not constant, a param that depends on more than consts and params, a var's
///   initial value that is per-particle, a domain / lattice / run value that is not a constant or
///   param, a gid or seed that is not constant, an output interval that is per-particle;
/// - a var equation whose right side is per-particle outside a reduction, or whose `where` is
///   not global;
/// - `X[i]`/`X[j]`, r_ij, d_ij, n_ij outside pair bodies (and in `plus`, and r_ij … in `within`),
///   a field / r / id / gid without [i]/[j] inside a pair body, and a pair parameter used without
///   [i]/[j] whose argument is per-particle (per call site, with a note at the use);
/// - reductions, pair calls, rand() and integrators where they are not allowed: reductions and
///   pair calls only in step equations, rand() in step equations and field initial values,
///   integrators only in step equation right sides, none of them inside pair interactions;
///   corrector()'s first and verlet_v()'s second argument not a field, var or r.
void check_locality(Context& ctx);

}  // namespace naut::sema
