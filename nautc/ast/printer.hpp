#pragma once
/// AST printer: writes a Module as valid, conventionally formatted `.ntl`.
///
/// Needs: a Module from either front end (sema annotations are ignored).
/// Guarantees: parse(print(m)) prints identically to print(m) (print → parse → print is stable);
/// comments attached to items and equations are kept; numbers keep their spelling or, without
/// one, print with enough digits to round-trip exactly.
#include <string>

#include "ast/ast.hpp"

namespace naut::ast {

std::string print_module(const Module& module);
std::string print_expr(const Expr& expr);

}  // namespace naut::ast
