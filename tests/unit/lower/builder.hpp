#pragma once
// Builds small checked ast::Programs by hand, as sema would leave them, so lowering and code
// generation can be tested without the parser and checker. Shared by tests/unit/codegen.
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ast/program.hpp"

namespace naut::test {

class ProgramBuilder {
 public:
  explicit ProgramBuilder(int dim = 3) {
    p.dimensions = dim;
    p.modules.emplace_back();
    p.modules[0].name = "case";
    p.modules[0].file = 1;
    builtin("r", Type::vector(dim, Locality::per_particle));
    builtin("id", Type::scalar(Locality::per_particle));
    builtin("gid", Type::scalar(Locality::per_particle));
    builtin("t", Type::scalar(Locality::global));
    builtin("pi", Type::scalar(Locality::constant));
    builtin("r_ij", Type::vector(dim, Locality::pair));
    builtin("d_ij", Type::scalar(Locality::pair));
    builtin("n_ij", Type::vector(dim, Locality::pair));
    var("dt", 0.001);
  }

  int builtin(const std::string& name, Type t) { return add(name, ast::SymbolKind::builtin, t); }
  int field(const std::string& name, Shape shape = Shape::scalar, double init = 0) {
    int s = add(name, ast::SymbolKind::field, type(shape, Locality::per_particle));
    keep(num(init));
    p.symbols[s].init = kept_.back().get();
    return s;
  }
  int var(const std::string& name, double init = 0) {
    int s = add(name, ast::SymbolKind::var, Type::scalar(Locality::global));
    keep(num(init));
    p.symbols[s].init = kept_.back().get();
    return s;
  }
  int param(const std::string& name, double value) {
    int s = add(name, ast::SymbolKind::param, Type::scalar(Locality::param));
    ast::ConstValue v;
    v.type = Type::scalar();
    v.v[0] = value;
    p.symbols[s].value = v;
    keep(num(value));
    p.symbols[s].init = kept_.back().get();
    return s;
  }
  int constant(const std::string& name, double value) {
    int s = add(name, ast::SymbolKind::const_, Type::scalar());
    ast::ConstValue v;
    v.type = Type::scalar();
    v.v[0] = value;
    p.symbols[s].value = v;
    return s;
  }

  Type type(Shape s, Locality l) const {
    if (s == Shape::vector) return Type::vector(p.dimensions, l);
    if (s == Shape::matrix) return Type::matrix(p.dimensions, l);
    return {s, 0, l};
  }

  // ---- expressions
  static ast::ExprPtr num(double v) {
    auto e = ast::make_expr(ast::NumberLit{v, ""}, {});
    e->type = Type::scalar();
    return e;
  }
  ast::ExprPtr name(const std::string& n) const {
    int s = p.find(n);
    auto e = ast::make_expr(ast::NameRef{n, s}, {});
    if (s >= 0) e->type = p.symbols[s].type;
    return e;
  }
  ast::ExprPtr at(const std::string& n, ast::Side side) const {
    int s = p.find(n);
    auto e = ast::make_expr(ast::PairRef{n, side, s}, {});
    if (s >= 0) e->type = p.symbols[s].type;
    return e;
  }
  static ast::ExprPtr bin(ast::BinaryOp op, ast::ExprPtr a, ast::ExprPtr b) {
    Type t = a->type.locality >= b->type.locality ? a->type : b->type;
    if (a->type.shape == Shape::vector || b->type.shape == Shape::vector)
      t.shape = Shape::vector, t.dim = std::max(a->type.dim, b->type.dim);
    t.locality = std::max(a->type.locality, b->type.locality);
    auto e = ast::make_expr(ast::Binary{op, std::move(a), std::move(b)}, {});
    e->type = t;
    return e;
  }
  static ast::ExprPtr add(ast::ExprPtr a, ast::ExprPtr b) {
    return bin(ast::BinaryOp::add, std::move(a), std::move(b));
  }
  static ast::ExprPtr mul(ast::ExprPtr a, ast::ExprPtr b) {
    return bin(ast::BinaryOp::mul, std::move(a), std::move(b));
  }
  static ast::ExprPtr call(const std::string& builtin, std::vector<ast::ExprPtr> args, Type t,
                           ast::CallKind kind = ast::CallKind::builtin) {
    ast::Call c;
    c.callee = builtin;
    c.builtin = builtin;
    c.kind = kind;
    c.args = std::move(args);
    auto e = ast::make_expr(std::move(c), {});
    e->type = t;
    return e;
  }
  /// sum/mean/max/min over all particles.
  static ast::ExprPtr reduce(const std::string& op, ast::ExprPtr arg) {
    Type t = arg->type;
    t.locality = Locality::global;
    std::vector<ast::ExprPtr> args;
    args.push_back(std::move(arg));
    return call(op, std::move(args), t, ast::CallKind::reduction);
  }
  static ast::ExprPtr rand(double lo, double hi, Locality l = Locality::per_particle) {
    std::vector<ast::ExprPtr> args;
    args.push_back(num(lo));
    args.push_back(num(hi));
    return call("rand", std::move(args), Type::scalar(l));
  }

  /// A pair call with its instance: `sum` is the summand (PairRefs at i/j), result its type.
  ast::ExprPtr pair(ast::ExprPtr sum, ast::WithinKind within = ast::WithinKind::cell,
                    ast::ExprPtr radius = nullptr, ast::ExprPtr plus = nullptr,
                    bool including_self = false) {
    ast::PairInstance inst;
    inst.pair = 0;
    inst.within_kind = within;
    inst.within = std::move(radius);
    inst.including_self = including_self;
    inst.result = sum->type;
    inst.result.locality = Locality::per_particle;
    inst.sum = std::move(sum);
    inst.plus = std::move(plus);
    ast::Call c;
    c.callee = "p" + std::to_string(p.pair_instances.size());
    c.kind = ast::CallKind::pair;
    c.instance = static_cast<int>(p.pair_instances.size());
    auto e = ast::make_expr(std::move(c), {});
    e->type = inst.result;
    p.pair_instances.push_back(std::move(inst));
    return e;
  }

  // ---- equations
  void eq(const std::string& lhs, ast::ExprPtr rhs, ast::ExprPtr where = nullptr,
          const std::string& label = "") {
    ast::Equation e;
    if (!label.empty()) e.name = ast::Ident{label, {}};
    e.lhs = ast::Ident{lhs, {1, line_, 1, line_, 2}};
    e.rhs = std::move(rhs);
    e.where = std::move(where);
    e.range = {1, line_, 1, line_, 10};
    ++line_;
    eqs_.push_back(std::move(e));
  }

  /// Finishes the program: the step item and the pointers sema sets; fixes pair call pointers.
  ast::Program& done() {
    ast::StepDecl step;
    step.equations = std::move(eqs_);
    p.modules[0].items.push_back(ast::Item{std::move(step), {}, {}});
    p.step = &std::get<ast::StepDecl>(p.modules[0].items.back().node);
    for (const auto& e : p.step->equations) {
      link(*e.rhs);
      if (e.where) link(*e.where);
    }
    return p;
  }

  ast::Program p;

 private:
  int add(const std::string& name, ast::SymbolKind k, Type t) {
    ast::Symbol s;
    s.name = name;
    s.kind = k;
    s.type = t;
    p.symbols.push_back(s);
    return static_cast<int>(p.symbols.size()) - 1;
  }
  void keep(ast::ExprPtr e) { kept_.push_back(std::move(e)); }
  void link(const ast::Expr& e) {
    if (const auto* c = std::get_if<ast::Call>(&e.node)) {
      if (c->kind == ast::CallKind::pair) p.pair_instances[c->instance].call = c;
      for (const auto& a : c->args) link(*a);
    } else if (const auto* b = std::get_if<ast::Binary>(&e.node)) {
      link(*b->lhs);
      link(*b->rhs);
    }
  }
  std::vector<ast::Equation> eqs_;
  std::vector<ast::ExprPtr> kept_;
  std::uint32_t line_ = 10;
};

}  // namespace naut::test
