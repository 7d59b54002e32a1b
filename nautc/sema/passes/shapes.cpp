#include "sema/passes/shapes.hpp"

#include <algorithm>

#include "sema/lookup.hpp"
#include "sema/passes/typer.hpp"
#include "sema/sites.hpp"

namespace naut::sema {

namespace {

Locality max_loc(Locality a, Locality b) {
  return std::max(a, b);
}
Type with(Type t, Locality l) {
  t.locality = l;
  return t;
}
Type unknown(Locality l = Locality::constant) {
  return Type{Shape::unknown, 0, l};
}
const char* op_text(ast::BinaryOp op) {
  static const char* texts[] = {
      "+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "!=", "and", "or"};
  return texts[static_cast<int>(op)];
}

}  // namespace

std::string a_shape(Type t) {
  switch (t.shape) {
    case Shape::scalar:
      return "a scalar";
    case Shape::vector:
      return "a vector";
    case Shape::matrix:
      return "a matrix";
    case Shape::boolean:
      return "a boolean";
    default:
      return "an unknown value";
  }
}

Typer::Typer(Context& ctx) : ctx_(ctx), instance_typed_(ctx.program.pair_instances.size(), false) {}

Type Typer::bad(const ast::Expr& at, const std::string& message) {
  ctx_.error(at.range, message);
  return unknown(at.type.locality);
}

Type Typer::type(ast::Expr& e) {
  Type t = std::visit(
      [&](auto& n) -> Type {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, ast::NumberLit>) return Type::scalar();
        if constexpr (std::is_same_v<N, ast::BoolLit>) return Type::boolean();
        if constexpr (std::is_same_v<N, ast::NameRef>) return name(e, n);
        if constexpr (std::is_same_v<N, ast::PairRef>) return pair_ref(e, n);
        if constexpr (std::is_same_v<N, ast::Member>) return member(e, n);
        if constexpr (std::is_same_v<N, ast::Unary>) return unary(e, n);
        if constexpr (std::is_same_v<N, ast::Binary>) return binary(e, n);
        if constexpr (std::is_same_v<N, ast::Conditional>) return conditional(e, n);
        if constexpr (std::is_same_v<N, ast::Call>) return call(e, n);
        if constexpr (std::is_same_v<N, ast::VectorLit>) return vector_lit(e, n);
      },
      e.node);
  e.type = t;
  return t;
}

// ---------------------------------------------------------------- symbols

void Typer::ensure_symbol(int k, SourceRange use) {
  SymbolInfo& info = ctx_.info[static_cast<std::size_t>(k)];
  ast::Symbol& s = ctx_.program.symbols[static_cast<std::size_t>(k)];
  if (info.state == SymbolInfo::State::typed) return;
  if (info.state == SymbolInfo::State::typing) {
    ctx_.error(use, "'" + s.name + "' depends on itself");
    return;
  }
  if (!s.init) {
    info.state = SymbolInfo::State::typed;
    return;
  }
  info.state = SymbolInfo::State::typing;
  auto& init = const_cast<ast::Expr&>(*s.init);
  const Type t = type(init);
  if (s.kind == ast::SymbolKind::field)
    check_field(k, init, t);
  else
    s.type = symbol_type(k, t);
  info.state = SymbolInfo::State::typed;
}

Type Typer::symbol_type(int k, Type init) {
  const ast::Symbol& s = ctx_.program.symbols[static_cast<std::size_t>(k)];
  if (s.kind == ast::SymbolKind::let) return init;
  Type t = with(init, s.type.locality);
  if (!init.known()) return t;
  if (init.shape == Shape::boolean && s.kind != ast::SymbolKind::const_) {
    ctx_.error(s.init->range, "a " + kind_word(s) + " cannot hold a boolean; use 0 and 1");
    return unknown(s.type.locality);
  }
  if (s.name == "dt" && init.shape != Shape::scalar) {
    ctx_.error(s.init->range, "dt must be a scalar, not " + a_shape(init));
    return unknown(s.type.locality);
  }
  return t;
}

void Typer::check_field(int k, const ast::Expr& init, Type t) {
  ast::Symbol& s = ctx_.program.symbols[static_cast<std::size_t>(k)];
  if (!t.known()) return;
  if (t.shape == Shape::boolean) {
    ctx_.error(init.range, "a field cannot hold a boolean; use 0 and 1");
    return;
  }
  if (!s.type.known()) {
    s.type = with(t, Locality::per_particle);
    return;
  }
  if (s.type.same_shape(t)) return;
  if (t.shape == Shape::scalar && t.locality == Locality::constant) return;  // broadcast
  ctx_.error(init.range,
             "field '" + s.name + "' is declared " + shape_name(s.type.shape) +
                 ", but its initial value is " + a_shape(t) +
                 (t.shape == Shape::scalar ? " (only a constant scalar broadcasts)" : ""));
}

// ---------------------------------------------------------------- leaves

Type Typer::name(ast::Expr& e, const ast::NameRef& n) {
  if (n.symbol < 0) return unknown();
  ensure_symbol(n.symbol, e.range);
  return ctx_.program.symbols[static_cast<std::size_t>(n.symbol)].type;
}

Type Typer::pair_ref(ast::Expr& e, const ast::PairRef& p) {
  if (p.symbol < 0) return unknown(Locality::pair);
  ensure_symbol(p.symbol, e.range);
  return with(ctx_.program.symbols[static_cast<std::size_t>(p.symbol)].type, Locality::pair);
}

Type Typer::member(ast::Expr& e, const ast::Member& m) {
  if (!m.base) return unknown();
  const Type b = type(*m.base);
  const std::string& c = m.member;
  const int axis = c == "x" ? 0 : c == "y" ? 1 : c == "z" ? 2 : -1;
  SourceRange at = m.member_range.valid() ? m.member_range : e.range;
  if (!b.known()) return unknown(b.locality);
  if (axis < 0) {
    ctx_.error(at, "unknown component '." + c + "'; a vector has the components .x, .y and .z");
    return unknown(b.locality);
  }
  if (b.shape != Shape::vector) {
    ctx_.error(at, "'." + c + "' needs a vector, but this is " + a_shape(b));
    return unknown(b.locality);
  }
  if (axis >= b.dim) {
    ctx_.error(at, "'." + c + "' does not exist in a " + std::to_string(b.dim) + "-D case");
    return unknown(b.locality);
  }
  return Type::scalar(b.locality);
}

// ---------------------------------------------------------------- operators

Type Typer::unary(ast::Expr& e, const ast::Unary& u) {
  if (!u.operand) return unknown();
  const Type t = type(*u.operand);
  if (!t.known()) return t;
  if (u.op == ast::UnaryOp::not_) {
    if (t.shape == Shape::boolean) return t;
    return bad(*u.operand,
               "'not' needs a boolean, not " + a_shape(t) + "; use a comparison such as 'x > 0'");
  }
  if (t.shape == Shape::boolean) return bad(e, "cannot negate a boolean; use 'not'");
  return t;
}

Type Typer::binary(ast::Expr& e, const ast::Binary& b) {
  if (!b.lhs || !b.rhs) return unknown();
  const Type l = type(*b.lhs), r = type(*b.rhs);
  const Locality loc = max_loc(l.locality, r.locality);
  if (!l.known() || !r.known()) return unknown(loc);
  e.type.locality = loc;
  Type t = b.op >= ast::BinaryOp::lt ? compare(e, b, l, r) : arith(e, b, l, r);
  t.locality = loc;
  return t;
}

Type Typer::arith(ast::Expr& e, const ast::Binary& b, Type l, Type r) {
  const std::string op = op_text(b.op);
  if (l.shape == Shape::boolean || r.shape == Shape::boolean)
    return bad(l.shape == Shape::boolean ? *b.lhs : *b.rhs,
               "'" + op + "' cannot be applied to a boolean");
  switch (b.op) {
    case ast::BinaryOp::add:
    case ast::BinaryOp::sub:
      if (l.same_shape(r)) return l;
      return bad(e, b.op == ast::BinaryOp::add
                        ? "cannot add " + a_shape(l) + " and " + a_shape(r)
                        : "cannot subtract " + a_shape(r) + " from " + a_shape(l));
    case ast::BinaryOp::mul:
      if (l.shape == Shape::scalar) return r;
      if (r.shape == Shape::scalar) return l;
      if (l.shape == Shape::matrix && l.dim == r.dim) return r;
      if (l.shape == Shape::vector && r.shape == Shape::vector)
        return bad(e, "cannot multiply two vectors; use dot(a, b), outer(a, b) or emul(a, b)");
      return bad(e, "cannot multiply a vector by a matrix; write transpose(A) * v");
    case ast::BinaryOp::div:
      if (r.shape != Shape::scalar)
        return bad(*b.rhs, "the divisor must be a scalar, not " + a_shape(r));
      return l;
    default:
      if (l.shape != Shape::scalar)
        return bad(*b.lhs, "'^' needs a scalar base, not " + a_shape(l));
      if (r.shape != Shape::scalar)
        return bad(*b.rhs, "'^' needs a scalar exponent, not " + a_shape(r));
      return l;
  }
}

Type Typer::compare(ast::Expr& e, const ast::Binary& b, Type l, Type r) {
  const std::string op = op_text(b.op);
  if (b.op == ast::BinaryOp::and_ || b.op == ast::BinaryOp::or_) {
    for (const auto* side : {&b.lhs, &b.rhs}) {
      const Type t = (*side)->type;
      if (t.shape != Shape::boolean)
        return bad(**side, "'" + op + "' needs booleans, not " + a_shape(t) +
                               "; use a comparison such as 'x > 0'");
    }
    return Type::boolean();
  }
  if (b.op == ast::BinaryOp::eq || b.op == ast::BinaryOp::ne) {
    if (l.same_shape(r)) return Type::boolean();
    return bad(e, "'" + op + "' compares values of the same shape, not " + a_shape(l) + " and " +
                      a_shape(r));
  }
  for (const auto* side : {&b.lhs, &b.rhs}) {
    const Type t = (*side)->type;
    if (t.shape != Shape::scalar)
      return bad(**side,
                 "'" + op + "' compares scalars, not " + std::string(a_shape(t)).substr(2) + "s");
  }
  return Type::boolean();
}

Type Typer::conditional(ast::Expr& e, const ast::Conditional& c) {
  if (!c.cond || !c.then_expr || !c.else_expr) return unknown();
  const Type k = type(*c.cond), a = type(*c.then_expr), b = type(*c.else_expr);
  const Locality loc = max_loc(k.locality, max_loc(a.locality, b.locality));
  if (k.known() && k.shape != Shape::boolean)
    return bad(*c.cond, "the condition must be a boolean, not " + a_shape(k) +
                            "; use a comparison such as 'x > 0'");
  if (!k.known() || !a.known() || !b.known()) return unknown(loc);
  if (!a.same_shape(b))
    return bad(e, "the two branches have different shapes: " + a_shape(a) + " and " + a_shape(b));
  return with(a, loc);
}

Type Typer::vector_lit(ast::Expr& e, const ast::VectorLit& v) {
  Locality loc = Locality::constant;
  bool known = true;
  std::vector<Type> elems;
  for (const auto& x : v.elems) {
    elems.push_back(x ? type(*x) : unknown());
    loc = max_loc(loc, elems.back().locality);
    known = known && elems.back().known();
  }
  e.type.locality = loc;
  if (!known || elems.empty()) return unknown(loc);
  const int n = static_cast<int>(elems.size());
  const bool rows = elems[0].shape == Shape::vector;
  for (std::size_t k = 0; k < elems.size(); ++k) {
    const Type t = elems[k];
    if (rows ? t.shape == Shape::vector : t.shape == Shape::scalar) continue;
    return bad(*v.elems[k], rows ? "each row of a matrix must be a vector, not " + a_shape(t)
                                 : "the components of a vector must be scalars, not " + a_shape(t));
  }
  if ((ctx_.dim_known && n != ctx_.dim) || n > 3)
    return bad(e, std::string(rows ? "a matrix has " : "a vector has ") + std::to_string(ctx_.dim) +
                      (rows ? " rows" : " components") + " in a " + std::to_string(ctx_.dim) +
                      "-D case, but this one has " + std::to_string(n));
  for (std::size_t k = 0; rows && k < elems.size(); ++k)
    if (elems[k].dim != n)
      return bad(*v.elems[k], "each row of a matrix must have " + std::to_string(n) +
                                  " components, not " + std::to_string(elems[k].dim));
  return rows ? Type::matrix(n, loc) : Type::vector(n, loc);
}

// ---------------------------------------------------------------- calls

Type Typer::call(ast::Expr& e, ast::Call& c) {
  if (c.kind == ast::CallKind::function) {
    if (!c.expansion) return unknown();
    ctx_.enter_call(c.callee, e.range);
    const Type t = type(*c.expansion);
    ctx_.leave_call();
    return t;
  }
  std::vector<Type> args;
  Locality loc = Locality::constant;
  for (auto& a : c.args) {
    args.push_back(a ? type(*a) : unknown());
    loc = max_loc(loc, args.back().locality);
  }
  e.type.locality = loc;
  switch (c.kind) {
    case ast::CallKind::builtin:
      return builtin(e, c, args);
    case ast::CallKind::reduction:
      return reduction(e, c, args);
    case ast::CallKind::pair: {
      if (c.instance < 0) return unknown(Locality::per_particle);
      ctx_.enter_call(c.callee, e.range);
      type_instance(c.instance);
      ctx_.leave_call();
      return ctx_.program.pair_instances[static_cast<std::size_t>(c.instance)].result;
    }
    default:
      return unknown(loc);
  }
}

void Typer::type_instance(int index) {
  if (instance_typed_.size() <= static_cast<std::size_t>(index))
    instance_typed_.resize(ctx_.program.pair_instances.size(), false);
  if (instance_typed_[static_cast<std::size_t>(index)]) return;
  instance_typed_[static_cast<std::size_t>(index)] = true;
  auto& inst = ctx_.program.pair_instances[static_cast<std::size_t>(index)];
  const ast::PairDecl& p = *ctx_.program.pairs[static_cast<std::size_t>(inst.pair)];
  const int d = p.result == Shape::vector || p.result == Shape::matrix ? ctx_.dim : 0;
  inst.result = Type{p.result, static_cast<std::uint8_t>(d), Locality::per_particle};
  for (auto& l : inst.lets) ensure_symbol(l.symbol, l.value->range);
  if (inst.within) {
    const Type w = type(*inst.within);
    if (w.known() && w.shape != Shape::scalar)
      bad(*inst.within, "the interaction radius must be a scalar, not " + a_shape(w));
  }
  if (p.result == Shape::unknown && inst.sum) {  // no declared shape: the summand's at this call
    const Type t = type(*inst.sum);
    inst.result = t.known() ? Type{t.shape, t.dim, Locality::per_particle} : t;
    if (t.shape == Shape::boolean) inst.result = bad(*inst.sum, "a pair cannot sum booleans");
  }
  auto check = [&](ast::Expr* part, const ast::ExprPtr& written, const char* what) {
    if (!part) return;
    const Type t = type(*part);
    if (!t.known() || !inst.result.known() || t.same_shape(inst.result)) return;
    const std::string declared = p.result == Shape::unknown
                                     ? "its sum is " + a_shape(inst.result)
                                     : "it is declared " + shape_name(p.result);
    if (ctx_.error(written ? written->range : part->range, "pair '" + p.name.name +
                                                               "': " + declared + ", but its " +
                                                               what + " is " + a_shape(t)) &&
        p.result_range.valid())
      ctx_.note(p.result_range, "the result shape is declared here");
  };
  check(inst.sum.get(), p.sum, "sum");
  check(inst.plus.get(), p.plus, "plus term");
}

bool Typer::require(const ast::Expr& arg, Type t, Shape s, const std::string& who,
                    const char* what) {
  if (t.shape == s) return true;
  ctx_.error(arg.range, who + "() needs " + what + ", not " + a_shape(t));
  return false;
}

// ---------------------------------------------------------------- the pass

namespace {

void check_equation(Context& ctx, Typer& typer, const Site& s) {
  const Type rhs = typer.type(*s.expr);
  if (s.where) {
    const Type w = typer.type(*s.where);
    if (w.known() && w.shape != Shape::boolean)
      ctx.error(s.where->range, "the condition after 'where' must be a boolean, not " + a_shape(w) +
                                    "; use a comparison such as 'gid == 1'");
  }
  const int lhs = s.equation < static_cast<int>(ctx.equation_lhs.size())
                      ? ctx.equation_lhs[static_cast<std::size_t>(s.equation)]
                      : -1;
  if (lhs < 0 || !rhs.known()) return;
  typer.ensure_symbol(lhs, s.expr->range);
  const ast::Symbol& sym = ctx.program.symbols[static_cast<std::size_t>(lhs)];
  if (!sym.type.known() || sym.type.same_shape(rhs)) return;
  ctx.error(s.expr->range, "cannot assign " + a_shape(rhs) + " to " + kind_word(sym) + " '" +
                               sym.name + "', which is " + a_shape(sym.type));
}

}  // namespace

void check_shapes(Context& ctx) {
  Typer typer(ctx);
  for (const auto& s : collect_sites(ctx)) {
    if (s.kind == SiteKind::boundary) continue;
    if (s.kind == SiteKind::equation) {
      check_equation(ctx, typer, s);
    } else if (s.symbol >= 0) {
      typer.ensure_symbol(s.symbol, s.expr->range);
    } else {
      typer.type(*s.expr);
    }
  }
  for (std::size_t k = 0; k < ctx.program.symbols.size(); ++k)
    typer.ensure_symbol(static_cast<int>(k), {});
}

}  // namespace naut::sema
