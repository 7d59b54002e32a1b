#pragma once
/// Compile-time evaluation of constant expressions (sema folds consts, param defaults and the
/// values the checks need). Internal to sema.
#include <optional>
#include <string>
#include <vector>

#include "sema/context.hpp"

namespace naut::sema {

struct EvalOptions {
  bool report = false;  ///< report division by zero, domain errors, overflow
  bool params = false;  ///< a param evaluates to its default value (else: not constant)
};

/// The value of `e` when it is constant (built from literals, consts, pi, e_x…, kernel names,
/// built-in functions and fn expansions; with opts.params also params), else nullopt. Consts
/// referenced are folded on demand (and keep their value). Needs typed expressions.
std::optional<ast::ConstValue> evaluate(Context& ctx, const ast::Expr& e,
                                        const EvalOptions& opts = {});

/// The kernel id `e` denotes: a kernel name, a const defined as one, or a fn expansion that is
/// one; nullopt otherwise.
std::optional<int> kernel_of(const Context& ctx, const ast::Expr& e);

/// Folds symbol `k` (a const, or a param / var with opts.params) if not done yet; its value
/// stays in Symbol::value. Returns the value.
std::optional<ast::ConstValue> fold_symbol(Context& ctx, int k, const EvalOptions& opts);

/// A constant scalar (repeated) or vector's components, one per axis of the case; empty when
/// `e` is not constant or does not fold.
std::vector<double> fold_per_axis(Context& ctx, const ast::Expr& e);

/// A short decimal form of a folded scalar for messages ("0.01", "3", "1e-05").
std::string format_number(double x);

}  // namespace naut::sema
