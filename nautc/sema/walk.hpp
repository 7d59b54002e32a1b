#pragma once
/// Visiting an expression's direct children (not a fn call's expansion). Internal to sema.
#include <variant>

#include "ast/ast.hpp"

namespace naut::sema {

template <class E, class F>
void for_each_child(E& expr, F&& f) {
  std::visit(
      [&](auto& n) {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, ast::Member>) {
          if (n.base) f(*n.base);
        } else if constexpr (std::is_same_v<N, ast::Unary>) {
          if (n.operand) f(*n.operand);
        } else if constexpr (std::is_same_v<N, ast::Binary>) {
          if (n.lhs) f(*n.lhs);
          if (n.rhs) f(*n.rhs);
        } else if constexpr (std::is_same_v<N, ast::Conditional>) {
          if (n.cond) f(*n.cond);
          if (n.then_expr) f(*n.then_expr);
          if (n.else_expr) f(*n.else_expr);
        } else if constexpr (std::is_same_v<N, ast::Call>) {
          for (auto& a : n.args)
            if (a) f(*a);
        } else if constexpr (std::is_same_v<N, ast::VectorLit>) {
          for (auto& e : n.elems)
            if (e) f(*e);
        }
      },
      expr.node);
}

}  // namespace naut::sema
