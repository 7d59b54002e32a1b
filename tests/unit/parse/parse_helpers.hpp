#pragma once
// Test helpers for the parser and the printer: parse a snippet, dump an AST as text.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ast/printer.hpp"
#include "parse/parse.hpp"

namespace naut::test {

struct Parsed {
  SourceManager sources;
  Diagnostics diags{sources};
  std::uint32_t file = 0;
  ast::Module module;
  std::string errors() const { return diags.render(); }
};

inline std::unique_ptr<Parsed> parse(const std::string& text, const std::string& path = "t.ntl",
                                     const ParseOptions& opts = {}) {
  auto p = std::make_unique<Parsed>();
  p->file = p->sources.add(path, text);
  p->module = parse_module(p->file, p->diags, opts);
  return p;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// "L:C-L:C" (end column one past the end).
inline std::string where(const SourceRange& r) {
  return std::to_string(r.line) + ":" + std::to_string(r.col) + "-" + std::to_string(r.end_line) +
         ":" + std::to_string(r.end_col);
}

template <class T>
const T& item(const Parsed& p, std::size_t k) {
  return std::get<T>(p.module.items.at(k).node);
}
template <class T>
const T& as(const ast::ExprPtr& e) {
  return std::get<T>(e->node);
}

inline std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// An S-expression of `e` (numbers by value, not spelling; no ranges).
inline std::string dump(const ast::Expr& e);
inline std::string dump(const ast::ExprPtr& e) {
  return e ? dump(*e) : std::string("null");
}

inline std::string dump(const ast::Expr& e) {
  using namespace ast;
  static const char* bin[] = {
      "+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "!=", "and", "or"};
  std::string out;  // appended piece by piece (operator+ chains trip GCC 12's -Wrestrict)
  if (auto* n = std::get_if<NumberLit>(&e.node)) {
    out = num(n->value);
  } else if (auto* b = std::get_if<BoolLit>(&e.node)) {
    out = b->value ? "true" : "false";
  } else if (auto* n = std::get_if<NameRef>(&e.node)) {
    out = n->name;
  } else if (auto* r = std::get_if<PairRef>(&e.node)) {
    out = r->name;
    out.append(r->side == Side::i ? "[i]" : "[j]");
  } else if (auto* m = std::get_if<Member>(&e.node)) {
    out.append("(. ").append(dump(m->base)).append(" ").append(m->member).append(")");
  } else if (auto* u = std::get_if<Unary>(&e.node)) {
    out.append(u->op == UnaryOp::neg ? "(neg " : "(not ").append(dump(u->operand)).append(")");
  } else if (auto* b = std::get_if<Binary>(&e.node)) {
    out.append("(").append(bin[static_cast<int>(b->op)]).append(" ").append(dump(b->lhs));
    out.append(" ").append(dump(b->rhs)).append(")");
  } else if (auto* c = std::get_if<Conditional>(&e.node)) {
    out.append("(? ").append(dump(c->cond)).append(" ").append(dump(c->then_expr));
    out.append(" ").append(dump(c->else_expr)).append(")");
  } else if (auto* c = std::get_if<Call>(&e.node)) {
    out.append("(call ").append(c->callee);
    for (auto& a : c->args) out.append(" ").append(dump(a));
    out.append(")");
  } else {
    auto& v = std::get<VectorLit>(e.node);
    out = "[";
    for (std::size_t k = 0; k < v.elems.size(); ++k)
      out.append(k ? " " : "").append(dump(v.elems[k]));
    out.append("]");
  }
  return out;
}

/// The whole module as text (structure, names, values, comments; no ranges, no spellings).
inline std::string dump(const ast::Module& m) {
  using namespace ast;
  std::string out;
  auto line = [&](const std::string& s) { out += s + "\n"; };
  for (const Item& it : m.items) {
    for (auto& c : it.comments) line("# " + c);
    if (auto* d = std::get_if<Dimensions>(&it.node)) line("dimensions " + std::to_string(d->value));
    if (auto* u = std::get_if<Use>(&it.node)) line("use " + u->module.name);
    if (auto* s = std::get_if<Seed>(&it.node)) line("seed " + dump(s->value));
    if (auto* g = std::get_if<GlobalDecl>(&it.node)) {
      std::string s = "global " + std::to_string(static_cast<int>(g->kind));
      for (auto& b : g->items) s += " " + b.name.name + "=" + dump(b.value);
      line(s);
    }
    if (auto* f = std::get_if<FieldDecl>(&it.node))
      line("field " + f->name.name + " " + (f->shape ? shape_name(*f->shape) : "-") + " " +
           dump(f->init) + (f->antisymmetric ? " anti" : ""));
    if (auto* d = std::get_if<DomainDecl>(&it.node))
      for (auto& e : d->entries) line("domain " + e.key.name + "=" + dump(e.value));
    if (auto* p = std::get_if<ParticlesDecl>(&it.node)) {
      std::string s =
          "particles " + p->name.name + " " + std::to_string(static_cast<int>(p->source));
      for (auto& a : p->args) s += " " + a.name.name + "=" + dump(a.value);
      line(s + " path=" + p->path + " gid=" + (p->gid ? dump(p->gid) : "-"));
    }
    if (auto* f = std::get_if<FnDecl>(&it.node)) {
      std::string s = "fn " + f->name.name;
      for (auto& a : f->params) s += " " + a.name;
      line(s + " = " + dump(f->body));
    }
    if (auto* p = std::get_if<PairDecl>(&it.node)) {
      std::string s = "pair " + p->name.name;
      for (auto& a : p->params) s += " " + a.name;
      line(s + " : " + shape_name(p->result) + " within " +
           std::to_string(static_cast<int>(p->within_kind)) + " " + dump(p->within) +
           (p->including_self ? " self" : ""));
      for (auto& l : p->lets) line("  let " + l.name.name + " = " + dump(l.value));
      line("  sum " + dump(p->sum));
      line("  plus " + dump(p->plus));
    }
    if (auto* s = std::get_if<StepDecl>(&it.node)) {
      line("step");
      for (auto& e : s->equations) {
        for (auto& c : e.comments) line("  # " + c);
        line("  " + (e.name ? e.name->name + ": " : std::string()) + e.lhs.name + " = " +
             dump(e.rhs) + " where " + dump(e.where));
      }
    }
    if (auto* r = std::get_if<RunDecl>(&it.node))
      line("run " + std::to_string(static_cast<int>(r->kind)) + " " + dump(r->value));
    if (auto* o = std::get_if<OutputDecl>(&it.node)) {
      std::string s = "output " + dump(o->every) + " as " + (o->format ? o->format->name : "-");
      for (auto& f : o->fields) s += " " + f.name;
      line(s);
    }
  }
  return out;
}

/// The case from docs/language.md.
inline const char* doc_case() {
  return R"(// particle_damper.ntl
dimensions 3
use dem

const R    = 0.004
const mass = 7850 * 4/3 * R^3 * pi
param mu   = 0.1                  // ./case --set mu=0.2 overrides it
var   dt = 5e-4, A = 0            // globals that may change during the run

domain {
  cell     = 0.01
  min      = [-0.05, -0.05, -0.05]
  max      = [ 0.05,  0.05,  0.05]
  boundary = symmetric            // or one per axis: [periodic, symmetric, cutoff]
}

particles spheres = lattice(origin = [-9*R, -9*R, -0.05], size = [18*R, 18*R, 14*R], spacing = 2*R)

field a : vector = 0
field v : vector = [rand(-0.2, 0.2), rand(-0.2, 0.2), rand(-0.2, 0.2)]

pair sfm(v, p0, v0, m, R, A, B, k, c, tau) : vector within cell {
  let overlap = R[i] + R[j] - d_ij
  sum -(A[i]*exp(overlap / B[i]) + k*max(overlap, 0) - (c[i] + c[j])/2) * n_ij / m[i]
} plus (v0 * normalize(p0 - r) - v) / tau

step {
  contact: a = dem.hertz(v, om, R, mass, E, nu, mu) / mass
  A = -dot(sum(a * mass), e_z) / M
  v = euler(v, a, dt)
  r = euler(r, v, dt)
}

run until t >= 1
output every 10*dt as vtk fields a, v
)";
}

}  // namespace naut::test
