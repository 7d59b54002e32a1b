#pragma once
/// Deep copy of expressions (sema instantiates `fn` and `pair` bodies by cloning them).
///
/// Guarantees: the copy has the same nodes, ranges and annotations; Call::expansion is copied too.
#include "ast/ast.hpp"

namespace naut::ast {

ExprPtr clone(const Expr& expr);
inline ExprPtr clone(const ExprPtr& expr) {
  return expr ? clone(*expr) : nullptr;
}

}  // namespace naut::ast
