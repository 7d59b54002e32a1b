// The built-in function rules of the typer (see sema/builtins.hpp for the catalogue).
#include <algorithm>
#include <cmath>

#include "sema/builtins.hpp"
#include "sema/evaluate.hpp"
#include "sema/kernels.hpp"
#include "sema/passes/typer.hpp"

namespace naut::sema {

namespace {

Type unknown(Locality l) {
  return Type{Shape::unknown, 0, l};
}
Type with(Type t, Locality l) {
  t.locality = l;
  return t;
}
bool tensor(Type t) {
  return t.shape == Shape::scalar || t.shape == Shape::vector || t.shape == Shape::matrix;
}

}  // namespace

Type Typer::reduction(ast::Expr&, ast::Call& c, const std::vector<Type>& args) {
  const Type a = args[0];
  if (!a.known()) return unknown(Locality::global);
  if (c.builtin == "max" || c.builtin == "min") {
    if (a.shape != Shape::scalar)
      return with(bad(*c.args[0], c.builtin + "() over all particles needs a scalar, not " +
                                      a_shape(a) + "; for the element-wise " + c.builtin +
                                      " write " + c.builtin + "(a, b)"),
                  Locality::global);
    return Type::scalar(Locality::global);
  }
  if (!tensor(a))
    return with(bad(*c.args[0], c.builtin + "() cannot sum booleans"), Locality::global);
  return with(a, Locality::global);
}

Type Typer::builtin(ast::Expr& e, ast::Call& c, const std::vector<Type>& args) {
  const Builtin* b = find_builtin(c.builtin, static_cast<int>(args.size()));
  if (!b) return unknown(e.type.locality);
  const Locality loc = b->rule == BuiltinRule::rand ? Locality::per_particle : e.type.locality;
  if (b->rule == BuiltinRule::cross && ctx_.dim_known && ctx_.dim != 3)
    return bad(e, "cross() exists only in 3-D; in 2-D use perp(v) or a.x*b.y - a.y*b.x");
  if (b->rule == BuiltinRule::perp && ctx_.dim_known && ctx_.dim != 2)
    return bad(e, "perp() exists only in 2-D; in 3-D use cross(a, b)");
  if (b->rule == BuiltinRule::identity) return Type::matrix(ctx_.dim);
  for (const Type& t : args)
    if (!t.known()) return unknown(loc);
  return with(builtin_shape(e, c, args), loc);
}

Type Typer::builtin_shape(ast::Expr& e, ast::Call& c, const std::vector<Type>& a) {
  const Builtin* b = find_builtin(c.builtin, static_cast<int>(a.size()));
  const std::string& n = c.builtin;
  auto arg = [&](std::size_t k) -> const ast::Expr& { return *c.args[k]; };
  auto no_bool = [&](std::size_t k) {
    if (tensor(a[k])) return true;
    bad(arg(k), n + "() needs a scalar, vector or matrix, not " + a_shape(a[k]));
    return false;
  };
  switch (b->rule) {
    case BuiltinRule::elementwise1:
      return no_bool(0) ? a[0] : unknown(Locality::constant);
    case BuiltinRule::elementwise2:
    case BuiltinRule::emul: {
      if (!no_bool(0) || !no_bool(1)) return unknown(Locality::constant);
      if (a[0].same_shape(a[1])) return a[0];
      if (b->rule == BuiltinRule::elementwise2 && a[1].shape == Shape::scalar) return a[0];
      if (b->rule == BuiltinRule::elementwise2 && a[0].shape == Shape::scalar) return a[1];
      return bad(e,
                 n + "() needs arguments of the same shape" +
                     std::string(b->rule == BuiltinRule::elementwise2 ? " (or one scalar)" : "") +
                     ", not " + a_shape(a[0]) + " and " + a_shape(a[1]));
    }
    case BuiltinRule::clamp: {
      if (!no_bool(0) || !no_bool(1) || !no_bool(2)) return unknown(Locality::constant);
      for (std::size_t k = 1; k < 3; ++k)
        if (!a[k].same_shape(a[0]) && a[k].shape != Shape::scalar)
          return bad(arg(k),
                     "clamp() needs bounds of the same shape as its value (or scalars), not " +
                         a_shape(a[k]));
      return a[0];
    }
    default:
      return builtin_vector(e, c, a);
  }
}

Type Typer::builtin_vector(ast::Expr& e, ast::Call& c, const std::vector<Type>& a) {
  const Builtin* b = find_builtin(c.builtin, static_cast<int>(a.size()));
  const std::string& n = c.builtin;
  auto need = [&](std::size_t k, Shape s, const char* what) {
    return require(*c.args[k], a[k], s, n, what);
  };
  switch (b->rule) {
    case BuiltinRule::dot:
    case BuiltinRule::outer:
      return product(c, a);
    case BuiltinRule::cross:
      if (!need(0, Shape::vector, "two vectors") || !need(1, Shape::vector, "two vectors")) break;
      return a[0];
    case BuiltinRule::perp:
    case BuiltinRule::normalize:
      if (!need(0, Shape::vector, "a vector")) break;
      return a[0];
    case BuiltinRule::norm:
      if (!need(0, Shape::vector, "a vector")) break;
      return Type::scalar();
    case BuiltinRule::matrix_unary:
      if (!need(0, Shape::matrix, "a matrix")) break;
      return a[0];
    case BuiltinRule::matrix_scalar:
      if (!need(0, Shape::matrix, "a matrix")) break;
      return Type::scalar();
    case BuiltinRule::matrix_vector:
      if (!need(0, Shape::matrix, "a matrix")) break;
      return Type::vector(a[0].dim);
    default:
      return builtin_other(e, c, a);
  }
  return unknown(Locality::constant);
}

// dot(a, b): vector . vector is a scalar, matrix . vector (M v) and vector . matrix (v^T M) are
// vectors, matrix . matrix is the matrix product. outer(a, b): vector x vector is a matrix; a
// scalar with anything scales it (the tensor product with a scalar).
Type Typer::product(ast::Call& c, const std::vector<Type>& a) {
  const std::string& n = c.builtin;
  const bool is_dot = n == "dot";
  for (std::size_t k = 0; k < 2; ++k) {
    const Shape s = a[k].shape;
    if (s == Shape::boolean || (is_dot && s == Shape::scalar))
      return bad(*c.args[k], is_dot ? "dot() needs vectors or matrices, not " + a_shape(a[k])
                                    : "outer() needs scalars or vectors, not " + a_shape(a[k]));
  }
  if (is_dot) {
    if (a[0].shape == Shape::vector && a[1].shape == Shape::vector) return Type::scalar();
    if (a[0].shape == Shape::matrix && a[1].shape == Shape::matrix) return a[0];
    return Type::vector(a[0].dim);
  }
  if (a[0].shape == Shape::scalar) return a[1];
  if (a[1].shape == Shape::scalar) return a[0];
  for (std::size_t k = 0; k < 2; ++k)
    if (a[k].shape == Shape::matrix)
      return bad(*c.args[k],
                 "outer() with a matrix would be a third-order tensor, which .ntl "
                 "does not have");
  return Type::matrix(a[0].dim);
}

Type Typer::builtin_other(ast::Expr& e, ast::Call& c, const std::vector<Type>& a) {
  const Builtin* b = find_builtin(c.builtin, static_cast<int>(a.size()));
  const std::string& n = c.builtin;
  auto arg = [&](std::size_t k) -> const ast::Expr& { return *c.args[k]; };
  auto scalar_at = [&](std::size_t k, const char* what) {
    if (a[k].shape == Shape::scalar) return true;
    bad(arg(k),
        std::string("the ") + what + " of " + n + "() must be a scalar, not " + a_shape(a[k]));
    return false;
  };
  switch (b->rule) {
    case BuiltinRule::if_:
      if (a[0].shape != Shape::boolean)
        return bad(arg(0), "the condition of if() must be a boolean, not " + a_shape(a[0]) +
                               "; use a comparison such as 'x > 0'");
      if (!a[1].same_shape(a[2]))
        return bad(e, "the two branches of if() have different shapes: " + a_shape(a[1]) + " and " +
                          a_shape(a[2]));
      return a[1];
    case BuiltinRule::rand:
      if (!scalar_at(0, "lower bound") || !scalar_at(1, "upper bound")) break;
      return Type::scalar();
    case BuiltinRule::elem:
      return elem(e, c, a);
    case BuiltinRule::integrator:
    case BuiltinRule::verlet_r: {
      const std::size_t last = a.size() - 1;
      for (std::size_t k = 1; k < last; ++k)
        if (!a[k].same_shape(a[0]) || !tensor(a[k]))
          return bad(e, n + "() needs values of the same shape, not " + a_shape(a[0]) + " and " +
                            a_shape(a[k]));
      if (!tensor(a[0])) return bad(arg(0), n + "() cannot integrate a boolean");
      if (!scalar_at(last, "time step")) break;
      return a[0];
    }
    case BuiltinRule::kernel:
      if (!canonical_kernel(*c.args[0]))
        return bad(arg(0), "the first argument of " + n +
                               "() must be a kernel name such as 'cubic' or 'wendland_c2'");
      if (!scalar_at(1, "distance") || !scalar_at(2, "support radius")) break;
      return Type::scalar();
    default:
      break;
  }
  return unknown(Locality::constant);
}

bool Typer::canonical_kernel(ast::Expr& arg) {
  const auto id = kernel_of(ctx_, arg);
  const auto k = id ? kernel_from_id(*id) : std::nullopt;
  if (!k) return false;
  if (auto* n = std::get_if<ast::NameRef>(&arg.node);
      n && n->symbol >= 0 &&
      ctx_.program.symbols[static_cast<std::size_t>(n->symbol)].kind == ast::SymbolKind::kernel)
    return true;
  // A const or fn standing for a kernel: the code generator sees the kernel name itself.
  const std::string name = std::string(family_name(k->family)) + "_" + std::to_string(k->dim) + "d";
  arg.node = ast::NameRef{name, ctx_.kernel_symbol(name)};
  arg.type = Type::scalar();
  return true;
}

Type Typer::elem(ast::Expr&, ast::Call& c, const std::vector<Type>& a) {
  if (a[0].shape != Shape::matrix && a[0].shape != Shape::vector)
    return bad(*c.args[0], "elem() needs a matrix or a vector, not " + a_shape(a[0]));
  const int rows = a[0].dim, cols = a[0].shape == Shape::matrix ? a[0].dim : 1;
  for (std::size_t k = 1; k < 3; ++k) {
    const ast::Expr& idx = *c.args[k];
    auto v = a[k].shape == Shape::scalar && a[k].locality == Locality::constant
                 ? evaluate(ctx_, idx)
                 : std::nullopt;
    if (!v || std::floor(v->v[0]) != v->v[0])
      return bad(idx, "elem() needs constant integer indices (0-based)");
    const int limit = k == 1 ? rows : cols;
    if (v->v[0] < 0 || v->v[0] >= limit)
      return bad(idx, "index " + format_number(v->v[0]) +
                          " is out of range: " + (k == 1 ? "rows" : "columns") +
                          " are numbered 0 to " + std::to_string(limit - 1));
  }
  return Type::scalar();
}

}  // namespace naut::sema
