// AST builder, expressions (parse tree of `expr` → ast::Expr).
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "parse/antlr_bits.hpp"

namespace naut::parse_detail {

using ast::ExprPtr;
using ast::make_expr;

namespace {

ast::BinaryOp binary_op(std::size_t type) {
  switch (type) {
    case P::ADD:
      return ast::BinaryOp::add;
    case P::SUB:
      return ast::BinaryOp::sub;
    case P::MUL:
      return ast::BinaryOp::mul;
    case P::DIV:
      return ast::BinaryOp::div;
    case P::POW:
      return ast::BinaryOp::pow;
    case P::LT:
      return ast::BinaryOp::lt;
    case P::LE:
      return ast::BinaryOp::le;
    case P::GT:
      return ast::BinaryOp::gt;
    case P::GE:
      return ast::BinaryOp::ge;
    case P::EQ:
      return ast::BinaryOp::eq;
    case P::NE:
      return ast::BinaryOp::ne;
    case P::AND:
      return ast::BinaryOp::and_;
    default:
      return ast::BinaryOp::or_;
  }
}

const ast::NameRef* as_name(const ExprPtr& e) {
  return std::get_if<ast::NameRef>(&e->node);
}

}  // namespace

ExprPtr Builder::expr(P::ExprContext* c) {
  if (!c || c->exception) {
    if (c) error(c->getStart(), "internal compiler error: incomplete parse tree");
    return nullptr;
  }
  if (auto* a = dynamic_cast<P::AtomExprContext*>(c)) return postfix(a->postfix());
  if (auto* b = dynamic_cast<P::BinaryExprContext*>(c)) {
    ExprPtr lhs = expr(b->lhs);
    if (!lhs) return nullptr;
    ExprPtr rhs = expr(b->rhs);
    if (!rhs) return nullptr;
    SourceRange r = SourceRange::span(lhs->range, rhs->range);
    return make_expr(ast::Binary{binary_op(b->op->getType()), std::move(lhs), std::move(rhs)}, r);
  }
  if (auto* u = dynamic_cast<P::UnaryExprContext*>(c)) {
    ExprPtr operand = expr(u->operand);
    if (!operand) return nullptr;
    auto op = u->op->getType() == P::NOT ? ast::UnaryOp::not_ : ast::UnaryOp::neg;
    return make_expr(ast::Unary{op, std::move(operand)}, range(c));
  }
  if (auto* q = dynamic_cast<P::ConditionalExprContext*>(c)) {
    ExprPtr cond = expr(q->cond);
    ExprPtr then_expr = cond ? expr(q->then) : nullptr;
    ExprPtr else_expr = then_expr ? expr(q->otherwise) : nullptr;
    if (!else_expr) return nullptr;
    SourceRange r = SourceRange::span(cond->range, else_expr->range);
    return make_expr(ast::Conditional{std::move(cond), std::move(then_expr), std::move(else_expr)},
                     r);
  }
  error(c->getStart(), "internal compiler error: unknown expression");
  return nullptr;
}

ExprPtr Builder::postfix(P::PostfixContext* c) {
  if (!c || c->exception) return nullptr;
  ExprPtr e = primary(c->primary());
  if (!e) return nullptr;
  auto ops = c->postfixOp();
  bool sum_name = c->primary()->getStart()->getType() == P::SUM;
  if (sum_name && (ops.empty() || !dynamic_cast<P::CallOpContext*>(ops[0]))) {
    error(c->primary()->getStart(), "expected '(' after 'sum'");
    return nullptr;
  }
  for (auto* op : ops) {
    e = apply_op(std::move(e), op);
    if (!e) return nullptr;
  }
  return e;
}

ExprPtr Builder::apply_op(ExprPtr base, P::PostfixOpContext* op) {
  SourceRange r = SourceRange::span(base->range, range(op));
  if (auto* m = dynamic_cast<P::MemberOpContext*>(op)) {
    antlr4::Token* id = m->ID()->getSymbol();
    return make_expr(ast::Member{std::move(base), text(id), range(id)}, r);
  }
  if (auto* call = dynamic_cast<P::CallOpContext*>(op)) {
    ast::Call out;
    out.callee_range = base->range;
    if (auto* n = as_name(base)) {
      out.callee = n->name;
    } else if (auto* mem = std::get_if<ast::Member>(&base->node); mem && as_name(mem->base)) {
      out.callee = as_name(mem->base)->name + "." + mem->member;
    } else {
      error(op->getStart(), "only a function name (NAME or MODULE.NAME) can be called");
      return nullptr;
    }
    for (auto* a : call->expr()) {
      ExprPtr arg = expr(a);
      if (!arg) return nullptr;
      out.args.push_back(std::move(arg));
    }
    return make_expr(std::move(out), r);
  }
  auto* sub = dynamic_cast<P::SubscriptOpContext*>(op);
  const ast::NameRef* n = as_name(base);
  if (!n) {
    error(op->getStart(), "a subscript [i] or [j] can only follow a name");
    return nullptr;
  }
  P::ExprContext* inner = sub->expr();
  std::string side;
  if (inner->getStart() == inner->getStop() && inner->getStart()->getType() == P::ID)
    side = text(inner->getStart());
  if (side != "i" && side != "j") {
    error(range(inner), gidx(inner->getStart()),
          "expected 'i' or 'j' in the subscript of '" + n->name + "'");
    return nullptr;
  }
  ast::PairRef ref{n->name, side == "i" ? ast::Side::i : ast::Side::j, -1};
  return make_expr(std::move(ref), r);
}

ExprPtr Builder::primary(P::PrimaryContext* c) {
  if (!c || c->exception) return nullptr;
  if (auto* n = dynamic_cast<P::NumberLitContext*>(c)) return number(n->NUMBER()->getSymbol());
  if (dynamic_cast<P::BoolLitContext*>(c))
    return make_expr(ast::BoolLit{c->getStart()->getType() == P::TRUE}, range(c));
  if (dynamic_cast<P::NameRefContext*>(c))
    return make_expr(ast::NameRef{text(c->getStart()), -1}, range(c));
  if (auto* p = dynamic_cast<P::ParenExprContext*>(c)) {
    ExprPtr inner = expr(p->expr());
    if (inner) inner->range = range(c);  // the range covers the parentheses
    return inner;
  }
  auto* v = dynamic_cast<P::VectorLitContext*>(c);
  ast::VectorLit out;
  for (auto* e : v->expr()) {
    ExprPtr elem = expr(e);
    if (!elem) return nullptr;
    out.elems.push_back(std::move(elem));
  }
  return make_expr(std::move(out), range(c));
}

ExprPtr Builder::number(antlr4::Token* t) {
  std::string spelling = text(t);
  double value = 0;
  auto [ptr, ec] = std::from_chars(spelling.data(), spelling.data() + spelling.size(), value);
  if (ec == std::errc::result_out_of_range) value = std::strtod(spelling.c_str(), nullptr);
  if (std::isinf(value) || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    error(t, "number '" + spelling + "' is out of range");
    return nullptr;
  }
  (void)ptr;
  return make_expr(ast::NumberLit{value, std::move(spelling)}, range(t));
}

}  // namespace naut::parse_detail
