#include "codegen/expr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "codegen/codegen.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

using ast::Call;
using ast::CallKind;
using ast::Expr;
using ast::SymbolKind;
using Where = ExprContext::Where;

namespace {

std::string builtin_name(const Call& c) {
  return c.builtin.empty() ? c.callee : c.builtin;
}

std::string literal(double v) {
  std::string s = cpp_double(v);
  return v < 0 || std::signbit(v) ? "(" + s + ")" : s;
}

const std::set<std::string>& plain_functions() {
  static const std::set<std::string> names = {
      "abs",  "sqrt",      "cbrt",  "exp",   "log",     "log10",     "sin",   "cos",
      "tan",  "asin",      "acos",  "atan",  "sinh",    "cosh",      "tanh",  "floor",
      "ceil", "round",     "sign",  "atan2", "pow",     "min",       "max",   "clamp",
      "mod",  "dot",       "cross", "perp",  "norm",    "normalize", "outer", "emul",
      "ediv", "transpose", "trace", "det",   "inverse", "eigvals"};
  return names;
}

}  // namespace

ExprEmitter::ExprEmitter(const lower::LoopProgram& lp) : lp_(lp), p_(*lp.program) {}

// ---------------------------------------------------------------- names

std::string ExprEmitter::value_type(const Type& t) const {
  switch (t.shape) {
    case Shape::vector:
      return "V";
    case Shape::matrix:
      return "M";
    case Shape::boolean:
      return "bool";
    default:
      return "double";
  }
}

std::string ExprEmitter::field_array(int s) const {
  const std::string& n = p_.symbols[s].name;
  if (p_.symbols[s].kind == SymbolKind::builtin && (n == "r" || n == "id" || n == "gid"))
    return "P." + n;
  return "P." + mangle("f_", n);
}

std::string ExprEmitter::history(int s) const {
  const bool field = p_.symbols[s].kind == SymbolKind::field || s == lp_.r_symbol;
  return (field ? "P." : "G.") + mangle("h_", p_.symbols[s].name);
}

std::string ExprEmitter::global(int s) const {
  if (p_.symbols[s].name == "dt") return "G.dt";
  return "G." + mangle("g_", p_.symbols[s].name);
}

std::string ExprEmitter::constant(int s) const {
  return mangle("c_", p_.symbols[s].name);
}
std::string ExprEmitter::let(int s) const {
  return mangle("l_", p_.symbols[s].name);
}
std::string ExprEmitter::buffer(int s) const {
  return "S." + mangle("b_", p_.symbols[s].name);
}

std::string ExprEmitter::const_value(const ast::ConstValue& v) const {
  const int d = v.type.dim;
  if (v.type.shape == Shape::boolean) return v.v[0] != 0 ? "true" : "false";
  if (v.type.shape == Shape::vector) {
    std::string s = "V{{";
    for (int k = 0; k < d; ++k) s += (k ? ", " : "") + cpp_double(v.v[k]);
    return s + "}}";
  }
  if (v.type.shape == Shape::matrix) {
    std::string s = "M{{";
    for (int r = 0; r < d; ++r) {
      s += r ? ", {" : "{";
      for (int c = 0; c < d; ++c) s += (c ? ", " : "") + cpp_double(v.v[r * d + c]);
      s += "}";
    }
    return s + "}}";
  }
  return literal(v.v[0]);
}

std::string ExprEmitter::kernel_struct(int id) {
  static const char* const families[] = {"quadratic", "cubic",    "wendland_c2", "wendland_c4",
                                         "quintic",   "gaussian", "tophat",      "cone"};
  const int family = id / 4, dim = id % 4;
  assert(family >= 0 && family < 8 && dim >= 1 && "internal compiler error: bad kernel id");
  return fmt::format("nrt::kernels::{}<{}>", families[family], dim);
}

// ---------------------------------------------------------------- leaves

std::string ExprEmitter::particle_value(int s, const char* index, const ExprContext& ctx) const {
  if (index[0] == 'i' && ctx.current) {
    auto it = ctx.current->find(s);
    if (it != ctx.current->end()) return it->second;
  }
  if (index[0] == 'j' && ctx.at_j) {
    auto it = ctx.at_j->find(s);
    if (it != ctx.at_j->end()) return it->second + "[j]";
  }
  const std::string& n = p_.symbols[s].name;
  const std::string a = field_array(s) + "[" + index + "]";
  if (p_.symbols[s].kind == SymbolKind::builtin && (n == "id" || n == "gid"))
    return "static_cast<double>(" + a + ")";
  return a;
}

std::string ExprEmitter::name_ref(int s, const std::string& spelled, const ExprContext& ctx) const {
  assert(s >= 0 && "internal compiler error: unresolved name in codegen");
  const ast::Symbol& sym = p_.symbols[s];
  // a per-particle condition seen from the other end of a pair (half.cpp's guards at j)
  const char* at = ctx.swap_sides && ctx.where == Where::particle ? "j" : "i";
  switch (sym.kind) {
    case SymbolKind::field:
      return particle_value(s, at, ctx);
    case SymbolKind::var:
      if (sym.name == "dt") return ctx.user_dt ? "G.dt" : "s.dt";
      return global(s);
    case SymbolKind::param:
      return global(s);
    case SymbolKind::const_:
      return constant(s);
    case SymbolKind::let:
      return let(s);
    case SymbolKind::kernel:
      return std::to_string(static_cast<int>(sym.value->scalar()));
    default:
      break;
  }
  const std::string& n = sym.name;
  if (n == "r" || n == "id" || n == "gid") return particle_value(s, at, ctx);
  if (n == "t") return "s.t";
  if (n == "dt") return ctx.user_dt ? "G.dt" : "s.dt";
  if (n == "pi") return cpp_double(3.14159265358979323846);
  if (n == "e_x" || n == "e_y" || n == "e_z") return fmt::format("V::unit({})", n[2] - 'x');
  if (n == "r_ij" || n == "d_ij" || n == "n_ij") return n;
  if (sym.value) return const_value(*sym.value);
  assert(false && "internal compiler error: a built-in name codegen does not know");
  return spelled;
}

std::string ExprEmitter::integer(const Expr& e, const char* type, const ExprContext& ctx) const {
  double v = 0;
  bool known = false;
  if (const auto* n = std::get_if<ast::NumberLit>(&e.node)) known = true, v = n->value;
  const int s = lower::symbol_of(p_, e);
  if (!known && s >= 0 && p_.symbols[s].kind == SymbolKind::const_ && p_.symbols[s].value)
    known = true, v = p_.symbols[s].value->scalar();
  if (known && v == std::floor(v) && std::fabs(v) < 9e15)
    return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("static_cast<{}>({})", type, emit(e, ctx));
}

int ExprEmitter::int_arg(const Expr& e) const {
  if (const auto* n = std::get_if<ast::NumberLit>(&e.node)) return static_cast<int>(n->value);
  int s = lower::symbol_of(p_, e);
  if (s >= 0 && p_.symbols[s].value) return static_cast<int>(p_.symbols[s].value->scalar());
  if (const auto* u = std::get_if<ast::Unary>(&e.node); u && u->op == ast::UnaryOp::neg)
    return -int_arg(*u->operand);
  assert(false && "internal compiler error: expected a constant integer");
  return 0;
}

// ---------------------------------------------------------------- operators

std::string ExprEmitter::emit_as(const Expr& e, const Type& target, const ExprContext& ctx) const {
  std::string s = emit(e, ctx);
  if (e.type.shape == Shape::scalar && target.shape == Shape::vector) return "V::splat(" + s + ")";
  if (e.type.shape == Shape::scalar && target.shape == Shape::matrix) return "M::splat(" + s + ")";
  return s;
}

std::string ExprEmitter::binary(const ast::Binary& b, const ExprContext& ctx) const {
  using ast::BinaryOp;
  if (b.op == BinaryOp::pow && ctx.where == Where::pair)
    if (const auto* base = std::get_if<ast::NameRef>(&b.lhs->node); base && base->name == "d_ij")
      if (const auto* k = std::get_if<ast::NumberLit>(&b.rhs->node);
          k && k->value > 0 && k->value <= 16 && std::fmod(k->value, 2.0) == 0.0)
        return k->value == 2 ? "d2" : fmt::format("nrt::ipow(d2, {})", k->value / 2);
  const std::string l = emit(*b.lhs, ctx);
  if (b.op == BinaryOp::pow) {
    // A small constant integer exponent is repeated multiplication (exact, fast).
    const Expr& x = *b.rhs;
    double v = 0;
    const bool known = known_number(x, v);
    if (known && v == std::floor(v) && std::fabs(v) <= 16)
      return fmt::format("nrt::ipow({}, {})", l, static_cast<int>(v));
    // A constant multiple of 1/4 (x^1.5, x^0.25): square roots, not a pow call.
    if (known && 4 * v == std::floor(4 * v) && std::fabs(v) <= 16 &&
        b.lhs->type.shape == Shape::scalar) {
      const int q = static_cast<int>(4 * v);
      const bool lanes = ctx.lane_rsqrt && !ctx.cse && q < 0 && (-q) % 4 == 2;
      return fmt::format("{}({}, {})", lanes ? "Q.qpow" : "nrt::qpow", l, q);
    }
    return fmt::format("nrt::pow({}, {})", l, emit(x, ctx));
  }
  if (b.op == BinaryOp::div) return divide(l, *b.rhs, ctx);
  static const char* const ops[] = {
      "+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "!=", "&&", "||"};
  return fmt::format("({} {} {})", l, ops[static_cast<int>(b.op)], emit(*b.rhs, ctx));
}

/// True when `e` is a number literal or a named constant (its value in v).
bool ExprEmitter::known_number(const Expr& e, double& v) const {
  if (const auto* n = std::get_if<ast::NumberLit>(&e.node)) return v = n->value, true;
  const int s = lower::symbol_of(p_, e);
  if (s >= 0 && p_.symbols[s].kind == SymbolKind::const_ && p_.symbols[s].value)
    return v = p_.symbols[s].value->scalar(), true;
  return false;
}

/// 4 (k + ½) when the scalar `e` is `x^(k + ½)` (k = 0..15, a constant exponent) or `sqrt(x)`,
/// with *base = x; else 0.
int ExprEmitter::half_power(const Expr& e, const Expr** base) const {
  if (e.type.shape != Shape::scalar) return 0;
  if (const auto* b = std::get_if<ast::Binary>(&e.node); b && b->op == ast::BinaryOp::pow) {
    double v = 0;
    if (!known_number(*b->rhs, v) || !(v > 0 && v <= 16) || 4 * v != std::floor(4 * v) ||
        static_cast<int>(4 * v) % 4 != 2 || b->lhs->type.shape != Shape::scalar)
      return 0;
    *base = b->lhs.get();
    return static_cast<int>(4 * v);
  }
  if (const auto* c = std::get_if<Call>(&e.node);
      c && c->kind == CallKind::builtin && builtin_name(*c) == "sqrt" && c->args.size() == 1 &&
      c->args[0]->type.shape == Shape::scalar) {
    *base = c->args[0].get();
    return 2;
  }
  return 0;
}

/// `l / rhs`; with ExprContext::lane_rsqrt and rhs = x^(k + ½) or sqrt(x), `l * Q.qpow(x, q)`.
std::string ExprEmitter::divide(const std::string& l, const Expr& rhs,
                                const ExprContext& ctx) const {
  const Expr* base = nullptr;
  const int q = ctx.lane_rsqrt && !ctx.cse ? half_power(rhs, &base) : 0;
  if (q > 0) return fmt::format("({} * Q.qpow({}, {}))", l, emit(*base, ctx), -q);
  return fmt::format("({} / {})", l, emit(rhs, ctx));
}

namespace {

bool is_mul_div(const ast::Expr& e) {
  const auto* b = std::get_if<ast::Binary>(&e.node);
  return b && (b->op == ast::BinaryOp::mul || b->op == ast::BinaryOp::div);
}

}  // namespace

/// A vector-valued chain of `*` and `/` whose other factors are scalars, with the vector
/// moved to the end: `((c*m_i)*m_j)*n_ij/d2` becomes `(((c*m_i)*m_j)/d2)*n_ij`, so a
/// division is one scalar division instead of one per component (docs/language.md,
/// "floating-point: what nautc reorders"). "" when `e` is no such chain or the vector is
/// already last.
std::string ExprEmitter::vector_chain(const Expr& e, const ExprContext& ctx) const {
  using ast::BinaryOp;
  if (e.type.shape != Shape::vector || !is_mul_div(e)) return "";
  std::vector<std::pair<BinaryOp, const Expr*>> factors;  // in evaluation order
  const Expr* x = &e;
  while (x->type.shape == Shape::vector && is_mul_div(*x)) {
    const auto& b = std::get<ast::Binary>(x->node);
    factors.emplace_back(b.op, b.rhs.get());
    x = b.lhs.get();
  }
  factors.emplace_back(BinaryOp::mul, x);
  std::reverse(factors.begin(), factors.end());
  std::size_t vec = factors.size();
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const Shape sh = factors[k].second->type.shape;
    if (sh == Shape::vector && vec == factors.size() && factors[k].first == BinaryOp::mul)
      vec = k;
    else if (sh != Shape::scalar)
      return "";  // two vectors, a matrix, or a division by a vector
  }
  const std::size_t first = vec == 0 ? 1 : 0;  // the first scalar factor
  if (vec + 1 == factors.size() || factors[first].first != BinaryOp::mul) return "";
  std::string scalar = emit(*factors[first].second, ctx);
  for (std::size_t k = first + 1; k < factors.size(); ++k)
    if (k != vec)
      scalar = factors[k].first == BinaryOp::mul
                   ? fmt::format("({} * {})", scalar, emit(*factors[k].second, ctx))
                   : divide(scalar, *factors[k].second, ctx);
  return fmt::format("({} * {})", scalar, emit(*factors[vec].second, ctx));
}

std::string ExprEmitter::vector_lit(const Expr& e, const ast::VectorLit& v,
                                    const ExprContext& ctx) const {
  std::string s = e.type.shape == Shape::matrix ? "M{{" : "V{{";
  for (std::size_t k = 0; k < v.elems.size(); ++k) {
    if (k) s += ", ";
    const Expr& el = *v.elems[k];
    if (const auto* row = std::get_if<ast::VectorLit>(&el.node);
        row && e.type.shape == Shape::matrix) {
      s += "{";
      for (std::size_t c = 0; c < row->elems.size(); ++c)
        s += (c ? ", " : "") + emit(*row->elems[c], ctx);
      s += "}";
    } else {
      s += emit(el, ctx);
    }
  }
  return s + "}}";
}

namespace {

/// Worth a temporary when repeated: an operation or call whose value is not a compile-time
/// constant (the C++ compiler folds those), not a name, literal or component.
bool cse_candidate(const Expr& e) {
  using namespace ast;
  if (e.type.locality == Locality::constant) return false;
  if (std::holds_alternative<NumberLit>(e.node) || std::holds_alternative<BoolLit>(e.node) ||
      std::holds_alternative<NameRef>(e.node) || std::holds_alternative<PairRef>(e.node) ||
      std::holds_alternative<Member>(e.node))
    return false;
  if (const auto* u = std::get_if<Unary>(&e.node)) return u->operand && cse_candidate(*u->operand);
  if (const auto* c = std::get_if<Call>(&e.node))  // its expansion is the candidate
    return c->kind != CallKind::function && c->kind != CallKind::pair &&
           c->kind != CallKind::reduction;
  return true;
}

}  // namespace

std::string ExprEmitter::emit(const Expr& e, const ExprContext& ctx) const {
  if (ctx.replace)
    if (auto it = ctx.replace->find(&e); it != ctx.replace->end()) return it->second;
  if (!ctx.cse) return emit_node(e, ctx);
  if (ctx.cse->counting) {
    std::string s = emit_node(e, ctx);
    if (cse_candidate(e)) {
      auto& [count, first] = ctx.cse->seen[s];
      if (count++ == 0) first = &e;
      if (!ctx.in_branch) ctx.cse->unconditional.insert(s);
    }
    return s;
  }
  if (!ctx.cse->names.empty() && cse_candidate(e)) {
    ExprContext raw = ctx;
    raw.cse = nullptr;
    auto it = ctx.cse->names.find(emit_node(e, raw));
    if (it != ctx.cse->names.end()) return it->second;
  }
  return emit_node(e, ctx);
}

std::string ExprEmitter::emit_node(const Expr& e, const ExprContext& ctx) const {
  using namespace ast;
  if (const auto* n = std::get_if<NumberLit>(&e.node)) return literal(n->value);
  if (const auto* b = std::get_if<BoolLit>(&e.node)) return b->value ? "true" : "false";
  if (const auto* n = std::get_if<NameRef>(&e.node))
    return name_ref(lower::symbol_of(p_, e), n->name, ctx);
  if (const auto* pr = std::get_if<PairRef>(&e.node)) {
    const int s = lower::symbol_of(p_, e);
    if (!lower::is_particle_symbol(p_, s)) return name_ref(s, pr->name, ctx);
    return particle_value(s, (pr->side == Side::j) != ctx.swap_sides ? "j" : "i", ctx);
  }
  if (const auto* m = std::get_if<Member>(&e.node)) {
    if (lower::is_qualified_name(p_, e)) return name_ref(lower::symbol_of(p_, e), m->member, ctx);
    const int k = m->member == "x" ? 0 : m->member == "y" ? 1 : 2;
    return fmt::format("{}[{}]", emit(*m->base, ctx), k);
  }
  if (const auto* u = std::get_if<Unary>(&e.node))
    return (u->op == UnaryOp::neg ? "(-" : "(!") + emit(*u->operand, ctx) + ")";
  if (const auto* b = std::get_if<Binary>(&e.node)) {
    std::string chain = vector_chain(e, ctx);
    return chain.empty() ? binary(*b, ctx) : chain;
  }
  if (const auto* c = std::get_if<Conditional>(&e.node))
    return choice(e, *c->cond, *c->then_expr, *c->else_expr, ctx);
  if (const auto* c = std::get_if<Call>(&e.node)) return call(e, *c, ctx);
  if (const auto* v = std::get_if<VectorLit>(&e.node)) return vector_lit(e, *v, ctx);
  assert(false && "internal compiler error: unknown expression");
  return "0";
}

std::string ExprEmitter::choice(const Expr& e, const Expr& cond, const Expr& a, const Expr& b,
                                const ExprContext& ctx) const {
  ExprContext branch = ctx;
  branch.in_branch = true;
  return fmt::format("({} ? {} : {})", emit(cond, ctx), emit_as(a, e.type, branch),
                     emit_as(b, e.type, branch));
}

// ---------------------------------------------------------------- calls

std::string ExprEmitter::args(const Call& c, const ExprContext& ctx) const {
  std::string s;
  for (std::size_t k = 0; k < c.args.size(); ++k) s += (k ? ", " : "") + emit(*c.args[k], ctx);
  return s;
}

std::string ExprEmitter::call(const Expr& e, const Call& c, const ExprContext& ctx) const {
  switch (c.kind) {
    case CallKind::function:
      assert(c.expansion && "internal compiler error: fn call without expansion");
      return emit_as(*c.expansion, e.type, ctx);
    case CallKind::pair:
      return pair_call(c, ctx);
    case CallKind::reduction:
      return reduction_call(c, ctx);
    default:
      return builtin(e, c, ctx);
  }
}

std::string ExprEmitter::builtin(const Expr& e, const Call& c, const ExprContext& ctx) const {
  const std::string b = builtin_name(c);
  if (plain_functions().count(b)) return fmt::format("nrt::{}({})", b, args(c, ctx));
  if (b == "identity") return "M::identity()";
  if (b == "if") return choice(e, *c.args[0], *c.args[1], *c.args[2], ctx);
  if (b == "elem" && c.args[0]->type.shape == Shape::vector)
    return fmt::format("{}[{}]", emit(*c.args[0], ctx), int_arg(*c.args[1]));
  if (b == "elem")
    return fmt::format("{}({}, {})", emit(*c.args[0], ctx), int_arg(*c.args[1]),
                       int_arg(*c.args[2]));
  if (b == "rand") {
    auto it = lp_.rand_sites.find(&c);
    assert(it != lp_.rand_sites.end() && "internal compiler error: unnumbered rand");
    const std::string id = ctx.where == Where::global ? "0" : "P.id[i]";
    return fmt::format("s.rand({}, {}, {}, {})", id, it->second, emit(*c.args[0], ctx),
                       emit(*c.args[1], ctx));
  }
  if (b == "kernel" || b == "kernel_deriv" || b == "kernel_deriv_over_d")
    return kernel_call(b, c, ctx);
  return integrator(b, c, ctx);
}

std::string ExprEmitter::integrator(const std::string& b, const Call& c,
                                    const ExprContext& ctx) const {
  auto arg = [&](std::size_t k) { return emit(*c.args.at(k), ctx); };
  auto hist = [&](std::size_t k) {
    const int s = lower::symbol_of(p_, *c.args.at(k));
    return lower::is_particle_symbol(p_, s) ? history(s) + "[i]" : history(s);
  };
  if (b == "euler" || b == "predictor")
    return fmt::format("nrt::{}({}, {}, {})", b, arg(0), arg(1), arg(2));
  if (b == "corrector") return fmt::format("nrt::corrector({}, {}, {})", hist(0), arg(1), arg(2));
  if (b == "verlet_r")
    return fmt::format("nrt::verlet_r({}, {}, {}, {})", arg(0), arg(1), arg(2), arg(3));
  if (b == "verlet_v")
    return fmt::format("nrt::verlet_v({}, {}, {}, {})", arg(0), arg(1), hist(1), arg(2));
  assert(false && "internal compiler error: a built-in function codegen does not know");
  return "0";
}

std::string ExprEmitter::kernel_call(const std::string& b, const Call& c,
                                     const ExprContext& ctx) const {
  const int id = int_arg(*c.args.at(0));
  const char* form = b == "kernel" ? "w" : b == "kernel_deriv" ? "dw" : "dw_over_d";
  return fmt::format("{}::{}({}, {})", kernel_struct(id), form, emit(*c.args.at(1), ctx),
                     emit(*c.args.at(2), ctx));
}

std::string ExprEmitter::pair_call(const Call& c, const ExprContext& ctx) const {
  auto it = lp_.sums.find(&c);
  assert(it != lp_.sums.end() && "internal compiler error: pair call not lowered");
  std::string s = it->second.stored ? sum_array(it->second.id) + "[i]" : sum_local(it->second.id);
  const ast::PairInstance& inst = p_.pair_instances.at(c.instance);
  if (!inst.plus) return s;
  ExprContext at_i = ctx;
  at_i.where = Where::particle;
  return fmt::format("({} + {})", s, emit_as(*inst.plus, inst.result, at_i));
}

std::string ExprEmitter::reduction_call(const Call& c, const ExprContext& ctx) const {
  auto it = lp_.reductions.find(&c);
  if (it != lp_.reductions.end()) return reduction(it->second);
  assert(ctx.inline_reductions && "internal compiler error: reduction not lowered");
  ExprContext inner;
  inner.where = Where::particle;
  inner.user_dt = ctx.user_dt;
  return fmt::format("s.reduce_{}(s.n, [&](int i) {{ return {}; }})", builtin_name(c),
                     emit(*c.args.at(0), inner));
}

}  // namespace naut::codegen
