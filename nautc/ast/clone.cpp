#include "ast/clone.hpp"

#include <type_traits>

namespace naut::ast {

namespace {

using Node = decltype(Expr::node);

std::vector<ExprPtr> clone_all(const std::vector<ExprPtr>& exprs) {
  std::vector<ExprPtr> out;
  out.reserve(exprs.size());
  for (const auto& e : exprs) out.push_back(clone(e));
  return out;
}

struct Cloner {
  Node operator()(const NumberLit& n) const { return n; }
  Node operator()(const BoolLit& b) const { return b; }
  Node operator()(const NameRef& n) const { return n; }
  Node operator()(const PairRef& p) const { return p; }
  Node operator()(const Member& m) const { return Member{clone(m.base), m.member, m.member_range}; }
  Node operator()(const Unary& u) const { return Unary{u.op, clone(u.operand)}; }
  Node operator()(const Binary& b) const { return Binary{b.op, clone(b.lhs), clone(b.rhs)}; }
  Node operator()(const Conditional& c) const {
    return Conditional{clone(c.cond), clone(c.then_expr), clone(c.else_expr)};
  }
  Node operator()(const Call& c) const {
    Call out;
    out.callee = c.callee;
    out.callee_range = c.callee_range;
    out.args = clone_all(c.args);
    out.kind = c.kind;
    out.builtin = c.builtin;
    out.target = c.target;
    out.instance = c.instance;
    out.expansion = clone(c.expansion);
    return out;
  }
  Node operator()(const VectorLit& v) const { return VectorLit{clone_all(v.elems)}; }
};

}  // namespace

ExprPtr clone(const Expr& expr) {
  auto e = std::make_unique<Expr>();
  e->node = std::visit(Cloner{}, expr.node);
  e->range = expr.range;
  e->type = expr.type;
  return e;
}

}  // namespace naut::ast
