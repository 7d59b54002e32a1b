#pragma once
/// Small helpers over checked expressions, shared by lowering and code generation.
///
/// Needs: an expression annotated by sema. Guarantees: `for_each_child` visits the operands an
/// evaluation uses, in evaluation order: a `fn` call's checked expansion (not its arguments), a
/// pair call's arguments are skipped (their substituted copies live in the PairInstance).
#include <string>

#include "ast/program.hpp"

namespace naut::lower {

template <class F>
void for_each_child(const ast::Expr& e, F&& f) {
  using namespace ast;
  std::visit(
      [&](const auto& n) {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, Member>) {
          if (n.base) f(*n.base);
        } else if constexpr (std::is_same_v<N, Unary>) {
          if (n.operand) f(*n.operand);
        } else if constexpr (std::is_same_v<N, Binary>) {
          if (n.lhs) f(*n.lhs);
          if (n.rhs) f(*n.rhs);
        } else if constexpr (std::is_same_v<N, Conditional>) {
          if (n.cond) f(*n.cond);
          if (n.then_expr) f(*n.then_expr);
          if (n.else_expr) f(*n.else_expr);
        } else if constexpr (std::is_same_v<N, Call>) {
          if (n.kind == CallKind::function) {
            if (n.expansion) f(*n.expansion);
          } else if (n.kind != CallKind::pair) {
            for (const auto& a : n.args)
              if (a) f(*a);
          }
        } else if constexpr (std::is_same_v<N, VectorLit>) {
          for (const auto& a : n.elems)
            if (a) f(*a);
        }
      },
      e.node);
}

/// The symbol a name refers to: NameRef::symbol, else a lookup by name (built-ins sema may
/// leave unresolved, module-qualified members "mod.x"); -1 when there is none.
inline int symbol_of(const ast::Program& p, const ast::Expr& e) {
  if (const auto* n = std::get_if<ast::NameRef>(&e.node))
    return n->symbol >= 0 ? n->symbol : p.find(n->name);
  if (const auto* n = std::get_if<ast::PairRef>(&e.node))
    return n->symbol >= 0 ? n->symbol : p.find(n->name);
  if (const auto* m = std::get_if<ast::Member>(&e.node)) {
    if (const auto* b = m->base ? std::get_if<ast::NameRef>(&m->base->node) : nullptr) {
      int s = b->symbol >= 0 ? b->symbol : p.find(b->name);
      if (s < 0 || p.symbols[s].kind == ast::SymbolKind::module)
        return p.find(b->name + "." + m->member);
    }
  }
  return -1;
}

/// Whether `e` reads one of the symbols in `symbols` (a name, a subscripted `x[i]`/`x[j]`, or
/// the base of a component `v.x`), anywhere among the operands for_each_child visits.
template <class Set>
bool reads_any(const ast::Program& p, const ast::Expr& e, const Set& symbols) {
  if (const int s = symbol_of(p, e); s >= 0 && symbols.count(s)) return true;
  bool found = false;
  for_each_child(e, [&](const ast::Expr& c) { found = found || reads_any(p, c, symbols); });
  return found;
}

/// True for a module-qualified name (`dem.E0`), as opposed to a component (`v.x`).
inline bool is_qualified_name(const ast::Program& p, const ast::Expr& e) {
  return std::holds_alternative<ast::Member>(e.node) && symbol_of(p, e) >= 0;
}

/// Per-particle storage: fields and the built-ins r, id, gid.
inline bool is_particle_symbol(const ast::Program& p, int s) {
  if (s < 0) return false;
  const auto& sym = p.symbols[s];
  if (sym.kind == ast::SymbolKind::field) return true;
  return sym.kind == ast::SymbolKind::builtin &&
         (sym.name == "r" || sym.name == "id" || sym.name == "gid");
}

/// The equation's name, else "line N" (how run-time messages identify it).
inline std::string equation_label(const ast::Equation& eq) {
  if (eq.name && !eq.name->name.empty()) return eq.name->name;
  return "line " + std::to_string(eq.range.line);
}

}  // namespace naut::lower
