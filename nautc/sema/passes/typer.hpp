#pragma once
/// The expression typer behind check_shapes (shapes.hpp). Internal to sema.
#include <vector>

#include "sema/context.hpp"

namespace naut::sema {

class Typer {
 public:
  explicit Typer(Context& ctx);

  /// Types `e` and everything below it (fn expansions, pair instances); returns e.type.
  Type type(ast::Expr& e);
  /// Types symbol `k` from its initial value (once); reports a cycle at `use`.
  void ensure_symbol(int k, SourceRange use);
  void type_instance(int index);

 private:
  Type name(ast::Expr& e, const ast::NameRef& n);
  Type pair_ref(ast::Expr& e, const ast::PairRef& p);
  Type member(ast::Expr& e, const ast::Member& m);
  Type unary(ast::Expr& e, const ast::Unary& u);
  Type binary(ast::Expr& e, const ast::Binary& b);
  Type arith(ast::Expr& e, const ast::Binary& b, Type l, Type r);
  Type compare(ast::Expr& e, const ast::Binary& b, Type l, Type r);
  Type conditional(ast::Expr& e, const ast::Conditional& c);
  Type vector_lit(ast::Expr& e, const ast::VectorLit& v);
  Type call(ast::Expr& e, ast::Call& c);
  Type reduction(ast::Expr& e, ast::Call& c, const std::vector<Type>& args);
  Type builtin(ast::Expr& e, ast::Call& c, const std::vector<Type>& args);
  Type builtin_shape(ast::Expr& e, ast::Call& c, const std::vector<Type>& a);
  Type builtin_vector(ast::Expr& e, ast::Call& c, const std::vector<Type>& a);
  Type builtin_other(ast::Expr& e, ast::Call& c, const std::vector<Type>& a);
  Type product(ast::Call& c, const std::vector<Type>& a);
  Type elem(ast::Expr& e, ast::Call& c, const std::vector<Type>& a);
  /// Whether `arg` denotes a kernel; rewrites a const / fn standing for one to the kernel name.
  bool canonical_kernel(ast::Expr& arg);
  Type symbol_type(int k, Type init);
  void check_field(int k, const ast::Expr& init, Type t);

  /// Reports `message` at `at` and returns Shape::unknown.
  Type bad(const ast::Expr& at, const std::string& message);
  bool require(const ast::Expr& arg, Type t, Shape s, const std::string& who, const char* what);

  Context& ctx_;
  std::vector<bool> instance_typed_;
};

/// "a scalar", "a vector", "a matrix", "a boolean".
std::string a_shape(Type t);

}  // namespace naut::sema
