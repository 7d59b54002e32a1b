// The parity proof of pair summands (see symmetry.hpp).
#include "lower/symmetry.hpp"

#include "lower/walk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>

namespace naut::lower {
namespace {

using namespace ast;

/// sign * (the value whose canonical text is body).
struct Canon {
  int sign = 1;
  std::string body;
};
using Opt = std::optional<Canon>;

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "#%.17g", v);
  return buf;
}

/// A literal number (or a negated one) as a double.
bool known_number(const Expr& e, double& v) {
  if (const auto* n = std::get_if<NumberLit>(&e.node)) {
    v = n->value;
    return true;
  }
  if (const auto* u = std::get_if<Unary>(&e.node); u && u->op == UnaryOp::neg && u->operand) {
    if (!known_number(*u->operand, v)) return false;
    v = -v;
    return true;
  }
  return false;
}

/// The value itself as text (its sign written out): for operands that must be equal, not ±.
std::string signed_text(const Canon& c) {
  return (c.sign < 0 ? "-" : "") + c.body;
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (std::size_t k = 0; k < parts.size(); ++k) s += (k ? "," : "") + parts[k];
  return s;
}

const std::set<std::string>& odd_builtins() {
  static const std::set<std::string> s{"sin",   "tan",     "asin",      "atan",     "sinh",
                                       "tanh",  "cbrt",    "sign",      "round",    "perp",
                                       "trace", "inverse", "normalize", "transpose"};
  return s;
}
const std::set<std::string>& even_builtins() {
  static const std::set<std::string> s{"abs", "cos", "cosh", "norm"};
  return s;
}
/// Linear in each argument: the signs multiply.
const std::set<std::string>& bilinear_builtins() {
  static const std::set<std::string> s{"dot", "emul", "cross", "outer", "ediv"};
  return s;
}

/// The canonical form of expressions of one pair instance, as written or with i <-> j swapped.
class Canonical {
 public:
  /// `skip`: nodes read as the factor 1 (the one-sided factors of a split summand).
  Canonical(const Program& p, const PairInstance& in, bool swapped,
            const std::set<const Expr*>* skip = nullptr)
      : p_(p), in_(in), swapped_(swapped), skip_(skip) {}

  Opt of(const Expr& e) const {
    if (skip_ && skip_->count(&e)) return Canon{1, "#1"};
    if (depth_ > 400) return std::nullopt;  // absurdly deep: not proved
    ++depth_;
    const Opt c = std::visit([&](const auto& n) { return node(e, n); }, e.node);
    --depth_;
    return c;
  }

 private:
  Opt node(const Expr&, const NumberLit& n) const {
    return Canon{n.value < 0 ? -1 : 1, number_text(std::fabs(n.value))};
  }
  Opt node(const Expr&, const BoolLit& b) const { return Canon{1, b.value ? "#true" : "#false"}; }
  Opt node(const Expr&, const PairRef& r) const { return at_side(r.name, r.side); }
  Opt node(const Expr&, const NameRef& n) const;
  Opt node(const Expr&, const Member& m) const {
    if (!m.base) return std::nullopt;
    const Opt b = of(*m.base);
    if (!b) return std::nullopt;
    return Canon{b->sign, b->body + "." + m.member};
  }
  Opt node(const Expr& e, const Unary& u) const {
    if (!u.operand) return std::nullopt;
    if (u.op == UnaryOp::neg) return sum(e);
    const Opt c = of(*u.operand);
    if (!c) return std::nullopt;
    return Canon{1, "!(" + signed_text(*c) + ")"};
  }
  Opt node(const Expr& e, const Binary& b) const;
  Opt node(const Expr&, const Conditional& c) const {
    if (!c.cond || !c.then_expr || !c.else_expr) return std::nullopt;
    return choice(*c.cond, *c.then_expr, *c.else_expr);
  }
  Opt node(const Expr& e, const Call& c) const;
  Opt node(const Expr&, const VectorLit& v) const;

  /// `name` at a side of the pair (after the swap).
  Opt at_side(const std::string& name, Side side) const {
    const bool at_i = (side == Side::i) != swapped_;
    return Canon{1, "@" + name + (at_i ? "[i]" : "[j]")};
  }

  Opt choice(const Expr& cond, const Expr& a, const Expr& b) const {
    const Opt c = of(cond), x = of(a), y = of(b);
    if (!c || !x || !y) return std::nullopt;
    if (x->sign != y->sign)  // no common sign to pull out: the branches as they are
      return Canon{1, "?(" + signed_text(*c) + "," + signed_text(*x) + "," + signed_text(*y) + ")"};
    return Canon{x->sign, "?(" + signed_text(*c) + "," + x->body + "," + y->body + ")"};
  }

  Opt sum(const Expr& e) const;
  bool terms(const Expr& e, int sign, std::vector<Canon>& out) const;
  Opt product(const Expr& e) const;
  bool factors(const Expr& e, int& sign, std::vector<std::string>& scalars,
               std::vector<std::string>& others) const;
  Opt power(const Expr& base, const Expr& exponent) const;
  Opt compare(const Binary& b) const;
  Opt builtin(const Call& c) const;
  bool all_args(const Call& c, std::vector<Canon>& out) const {
    for (const auto& a : c.args) {
      if (!a) return false;
      const Opt x = of(*a);
      if (!x) return false;
      out.push_back(*x);
    }
    return true;
  }

  const Program& p_;
  const PairInstance& in_;
  bool swapped_;
  const std::set<const Expr*>* skip_;
  mutable int depth_ = 0;
};

Opt Canonical::node(const Expr&, const NameRef& n) const {
  const Symbol* s = n.symbol >= 0 ? &p_.symbols.at(n.symbol) : nullptr;
  if (s && s->kind == SymbolKind::let) {
    for (const auto& l : in_.lets)
      if (l.symbol == n.symbol && l.value) return of(*l.value);
    return std::nullopt;
  }
  if (!s || s->kind == SymbolKind::builtin) {
    if (n.name == "r_ij" || n.name == "n_ij") return Canon{swapped_ ? -1 : 1, n.name};
    if (n.name == "d_ij") return Canon{1, n.name};
    if (n.name == "r" || n.name == "id" || n.name == "gid") return at_side(n.name, Side::i);
  }
  if (s && s->kind == SymbolKind::field) return at_side(n.name, Side::i);
  if (s && s->type.locality >= Locality::per_particle && s->kind != SymbolKind::kernel)
    return std::nullopt;  // something per particle or per pair this proof does not model
  return Canon{1, "$" + n.name};
}

Opt Canonical::node(const Expr& e, const Binary& b) const {
  if (!b.lhs || !b.rhs) return std::nullopt;
  switch (b.op) {
    case BinaryOp::add:
    case BinaryOp::sub:
      return sum(e);
    case BinaryOp::mul:
    case BinaryOp::div:
      return product(e);
    case BinaryOp::pow:
      return power(*b.lhs, *b.rhs);
    default:
      return compare(b);
  }
}

/// a ± b ± ...: the signed terms sorted by body, the sign of the first pulled out.
Opt Canonical::sum(const Expr& e) const {
  std::vector<Canon> out;
  if (!terms(e, 1, out)) return std::nullopt;
  if (out.size() == 1) return out[0];
  std::sort(out.begin(), out.end(), [](const Canon& x, const Canon& y) {
    return x.body != y.body ? x.body < y.body : x.sign < y.sign;
  });
  const int lead = out[0].sign;
  std::string body = "+(";
  for (const auto& t : out) body += (t.sign * lead > 0 ? "+" : "-") + t.body;
  return Canon{lead, body + ")"};
}

bool Canonical::terms(const Expr& e, int sign, std::vector<Canon>& out) const {
  if (const auto* b = std::get_if<Binary>(&e.node);
      b && b->lhs && b->rhs && (b->op == BinaryOp::add || b->op == BinaryOp::sub))
    return terms(*b->lhs, sign, out) && terms(*b->rhs, b->op == BinaryOp::sub ? -sign : sign, out);
  if (const auto* u = std::get_if<Unary>(&e.node); u && u->op == UnaryOp::neg && u->operand)
    return terms(*u->operand, -sign, out);
  const Opt c = of(e);
  if (!c) return false;
  out.push_back(Canon{sign * c->sign, c->body});
  return true;
}

/// a * b / c ...: scalar factors sorted (a divisor is the factor "1/" body), vector and
/// matrix factors in their order, every sign pulled out.
Opt Canonical::product(const Expr& e) const {
  int sign = 1;
  std::vector<std::string> scalars, others;
  if (!factors(e, sign, scalars, others)) return std::nullopt;
  std::sort(scalars.begin(), scalars.end());
  return Canon{sign, "*(" + join(scalars) + "|" + join(others) + ")"};
}

bool Canonical::factors(const Expr& e, int& sign, std::vector<std::string>& scalars,
                        std::vector<std::string>& others) const {
  if (skip_ && skip_->count(&e)) {
    scalars.push_back("#1");
    return true;
  }
  if (const auto* b = std::get_if<Binary>(&e.node);
      b && b->lhs && b->rhs && (b->op == BinaryOp::mul || b->op == BinaryOp::div)) {
    if (!factors(*b->lhs, sign, scalars, others)) return false;
    if (b->op == BinaryOp::mul) return factors(*b->rhs, sign, scalars, others);
    if (b->rhs->type.shape != Shape::scalar) return false;
    const Opt d = of(*b->rhs);
    if (!d) return false;
    sign *= d->sign;
    scalars.push_back("1/" + d->body);
    return true;
  }
  if (const auto* u = std::get_if<Unary>(&e.node); u && u->op == UnaryOp::neg && u->operand) {
    sign = -sign;
    return factors(*u->operand, sign, scalars, others);
  }
  const Opt c = of(e);
  if (!c) return false;
  sign *= c->sign;
  (e.type.shape == Shape::scalar ? scalars : others).push_back(c->body);
  return true;
}

/// base^k: an integer k keeps the sign of the base when odd and drops it when even; any other
/// exponent needs a base of sign +.
Opt Canonical::power(const Expr& base, const Expr& exponent) const {
  const Opt b = of(base);
  if (!b) return std::nullopt;
  double k = 0;
  if (known_number(exponent, k)) {
    const bool integer = std::nearbyint(k) == k && std::fabs(k) < 1e15;
    if (!integer) return Canon{1, "^(" + signed_text(*b) + "," + number_text(k) + ")"};
    const bool odd = std::fmod(std::fabs(k), 2.0) == 1.0;
    return Canon{odd ? b->sign : 1, "^(" + b->body + "," + number_text(k) + ")"};
  }
  const Opt x = of(exponent);
  if (!x) return std::nullopt;
  return Canon{1, "^(" + signed_text(*b) + "," + signed_text(*x) + ")"};
}

/// Comparisons and logic: boolean, sign +. a < b with both sides negated is b < a.
Opt Canonical::compare(const Binary& b) const {
  Opt x = of(*b.lhs), y = of(*b.rhs);
  if (!x || !y) return std::nullopt;
  if (x->sign != y->sign) {  // compare the values as they are
    x = Canon{1, signed_text(*x)};
    y = Canon{1, signed_text(*y)};
  }
  const bool negated = x->sign < 0;
  std::string op;
  switch (b.op) {
    case BinaryOp::gt:
    case BinaryOp::ge:
      std::swap(x, y);
      op = b.op == BinaryOp::gt ? "<" : "<=";
      break;
    case BinaryOp::lt:
    case BinaryOp::le:
      op = b.op == BinaryOp::lt ? "<" : "<=";
      break;
    case BinaryOp::eq:
    case BinaryOp::ne:
    case BinaryOp::and_:
    case BinaryOp::or_: {
      if (negated && (b.op == BinaryOp::and_ || b.op == BinaryOp::or_)) {
        x = Canon{1, signed_text(*x)};
        y = Canon{1, signed_text(*y)};
      }
      op = b.op == BinaryOp::eq     ? "=="
           : b.op == BinaryOp::ne   ? "!="
           : b.op == BinaryOp::and_ ? "&&"
                                    : "||";
      if (y->body < x->body) std::swap(x, y);
      return Canon{1, op + "(" + x->body + "," + y->body + ")"};
    }
    default:
      return std::nullopt;
  }
  if (negated) std::swap(x, y);
  return Canon{1, op + "(" + x->body + "," + y->body + ")"};
}

Opt Canonical::node(const Expr&, const Call& c) const {
  switch (c.kind) {
    case CallKind::function:
      return c.expansion ? of(*c.expansion) : std::nullopt;
    case CallKind::builtin:
      return builtin(c);
    default:
      return std::nullopt;  // pair sums, reductions: not modelled
  }
}

Opt Canonical::builtin(const Call& c) const {
  const std::string& name = c.builtin;
  if (name == "rand") return std::nullopt;  // a fresh number per call: no relation
  if (name == "if" && c.args.size() == 3 && c.args[0] && c.args[1] && c.args[2])
    return choice(*c.args[0], *c.args[1], *c.args[2]);
  if (name == "pow" && c.args.size() == 2 && c.args[0] && c.args[1])
    return power(*c.args[0], *c.args[1]);
  std::vector<Canon> a;
  if (!all_args(c, a) || a.empty()) return std::nullopt;
  int sign = 1;
  if (odd_builtins().count(name) && a.size() == 1) {
    sign = a[0].sign;
  } else if (even_builtins().count(name) && a.size() == 1) {
    sign = 1;
  } else if (bilinear_builtins().count(name) && a.size() == 2) {
    sign = a[0].sign * a[1].sign;
    const bool commutes =
        name == "emul" || (name == "dot" && c.args[0]->type.shape == Shape::vector &&
                           c.args[1]->type.shape == Shape::vector);
    if (commutes && a[1].body < a[0].body) std::swap(a[0], a[1]);
  } else if (name == "elem") {
    sign = a[0].sign;
    for (std::size_t k = 1; k < a.size(); ++k) a[k] = Canon{1, signed_text(a[k])};
  } else {  // any other function: of the arguments' values as they are
    for (auto& x : a) x = Canon{1, signed_text(x)};
  }
  std::vector<std::string> bodies;
  for (const auto& x : a) bodies.push_back(x.body);
  return Canon{sign, name + "(" + join(bodies) + ")"};
}

/// [a, b, c]: the elements' common sign pulled out (a literal 0 takes any sign).
Opt Canonical::node(const Expr&, const VectorLit& v) const {
  int sign = 0;
  bool mixed = false;
  std::vector<std::string> bodies, texts;
  for (const auto& el : v.elems) {
    if (!el) return std::nullopt;
    Opt x = of(*el);
    if (!x) return std::nullopt;
    double k = 1;
    const bool zero = known_number(*el, k) && k == 0.0;
    if (!zero) {
      if (sign != 0 && x->sign != sign) mixed = true;
      sign = x->sign;
    }
    bodies.push_back(x->body);
    texts.push_back(signed_text(*x));
  }
  if (mixed) return Canon{1, "[" + join(texts) + "]"};  // no common sign: the elements as they are
  return Canon{sign == 0 ? 1 : sign, "[" + join(bodies) + "]"};
}

}  // namespace

Parity pair_parity(const ast::Program& program, const ast::PairInstance& instance) {
  if (!instance.sum) return Parity::unknown;
  const Opt a = Canonical(program, instance, false).of(*instance.sum);
  const Opt b = Canonical(program, instance, true).of(*instance.sum);
  if (!a || !b || a->body != b->body) return Parity::unknown;
  return a->sign == b->sign ? Parity::symmetric : Parity::antisymmetric;
}

std::vector<Parity> half_loop_parities(const ast::Program& program, const Loop& loop) {
  if (loop.kind != LoopKind::all_pairs || loop.sums.empty()) return {};
  std::vector<Parity> out;
  for (const auto& s : loop.sums) {
    const auto& in = program.pair_instances.at(s.instance);
    if (in.within_kind != ast::WithinKind::all || in.including_self) return {};
    const Parity p = pair_parity(program, in);
    if (p == Parity::unknown) return {};
    out.push_back(p);
  }
  return out;
}

namespace {

enum Reads : unsigned { reads_i = 1, reads_j = 2, reads_pair = 4, reads_other = 8, reads_let = 16 };

/// What an expression of a pair body reads: values at i, at j, the pair (r_ij, d_ij, n_ij),
/// a let (computed once per pair, so never seen from the other end), or something else per
/// particle or random (then it is never a one-sided factor).
unsigned reads(const Program& p, const PairInstance& in, const Expr& e, int depth = 0) {
  if (depth > 400) return reads_other;
  if (const auto* r = std::get_if<PairRef>(&e.node)) return r->side == Side::i ? reads_i : reads_j;
  if (const auto* n = std::get_if<NameRef>(&e.node)) {
    const Symbol* s = n->symbol >= 0 ? &p.symbols.at(n->symbol) : nullptr;
    if (s && s->kind == SymbolKind::let) {
      for (const auto& l : in.lets)
        if (l.symbol == n->symbol && l.value) return reads_let | reads(p, in, *l.value, depth + 1);
      return reads_other;
    }
    if (n->name == "r_ij" || n->name == "n_ij" || n->name == "d_ij") return reads_pair;
    if (s && s->kind == SymbolKind::field) return reads_other;  // unsubscripted: not swapped
    if (!s || s->kind == SymbolKind::builtin)
      return n->name == "r" || n->name == "id" || n->name == "gid" ? reads_other : 0u;
    return s->type.locality >= Locality::per_particle && s->kind != SymbolKind::kernel ? reads_other
                                                                                       : 0u;
  }
  if (const auto* c = std::get_if<Call>(&e.node)) {
    if (c->kind == CallKind::function)
      return c->expansion ? reads(p, in, *c->expansion, depth + 1) : reads_other;
    if (c->kind != CallKind::builtin || c->builtin == "rand") return reads_other;
  }
  unsigned out = 0;
  lower::for_each_child(e, [&](const Expr& k) { out |= reads(p, in, k, depth + 1); });
  return out;
}

/// The one-sided scalar factors of `e`, a factor of the summand (divides: it is a divisor):
/// through products, quotients, negation and the linear arguments of dot, cross, outer, emul
/// and ediv's numerator; a factor is a whole subtree that reads only i or only j.
void collect_factors(const Program& p, const PairInstance& in, const Expr& e, bool divides,
                     std::vector<SideFactor>& out) {
  const unsigned r = reads(p, in, e);
  if (e.type.shape == Shape::scalar && (r == reads_i || r == reads_j)) {
    out.push_back(SideFactor{&e, divides});
    return;
  }
  if (const auto* b = std::get_if<Binary>(&e.node); b && b->lhs && b->rhs) {
    if (b->op == BinaryOp::mul) {
      collect_factors(p, in, *b->lhs, divides, out);
      collect_factors(p, in, *b->rhs, divides, out);
    } else if (b->op == BinaryOp::div) {
      collect_factors(p, in, *b->lhs, divides, out);
      if (b->rhs->type.shape == Shape::scalar) collect_factors(p, in, *b->rhs, !divides, out);
    }
    return;
  }
  if (const auto* u = std::get_if<Unary>(&e.node); u && u->op == UnaryOp::neg && u->operand)
    return collect_factors(p, in, *u->operand, divides, out);
  if (const auto* c = std::get_if<Call>(&e.node)) {
    if (c->kind == CallKind::function && c->expansion)
      return collect_factors(p, in, *c->expansion, divides, out);
    if (c->kind != CallKind::builtin || c->args.size() != 2 || !c->args[0] || !c->args[1]) return;
    const std::string& f = c->builtin;
    if (f == "dot" || f == "cross" || f == "outer" || f == "emul" || f == "ediv")
      collect_factors(p, in, *c->args[0], divides, out);
    if (f == "dot" || f == "cross" || f == "outer" || f == "emul")
      collect_factors(p, in, *c->args[1], divides, out);
  }
}

/// True when the sum's radius is the same seen from i and from j.
bool symmetric_radius(const ast::Program& program, const ast::PairInstance& in) {
  if (in.within_kind == ast::WithinKind::cell) return true;
  if (in.within_kind != ast::WithinKind::expr || !in.within) return false;
  if (in.within->type.locality < Locality::per_particle) return true;
  const Opt a = Canonical(program, in, false).of(*in.within);
  const Opt b = Canonical(program, in, true).of(*in.within);
  return a && b && a->body == b->body && a->sign == b->sign;
}

}  // namespace

std::vector<PairSplit> half_cells_splits(const ast::Program& program, const Loop& loop) {
  if (loop.kind != LoopKind::cells || loop.sums.empty()) return {};
  std::vector<PairSplit> out;
  for (const auto& s : loop.sums) {
    const auto& in = program.pair_instances.at(s.instance);
    if (in.including_self || !symmetric_radius(program, in) || !in.sum) return {};
    PairSplit split;
    split.parity = pair_parity(program, in);
    if (split.parity == Parity::unknown) {
      collect_factors(program, in, *in.sum, false, split.factors);
      std::set<const Expr*> skip;
      for (const auto& f : split.factors) skip.insert(f.expr);
      const Opt a = Canonical(program, in, false, &skip).of(*in.sum);
      const Opt b = Canonical(program, in, true, &skip).of(*in.sum);
      if (split.factors.empty() || !a || !b || a->body != b->body) return {};
      split.parity = a->sign == b->sign ? Parity::symmetric : Parity::antisymmetric;
    }
    out.push_back(std::move(split));
  }
  return out;
}

}  // namespace naut::lower
