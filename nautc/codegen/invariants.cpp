// Pair invariants: the terms of a neighbour pass's pair bodies that read only j's values (and
// globals), computed once per particle before the pass instead of once per pair.
//
// lib/sph.ntl's momentum sum reads p[j] / rho[j]^2 and m[j] / rho[j] for every neighbour j of
// every i: a division per pair that gives each j the same value every time. A hand-written SPH
// loop keeps them in per-particle arrays (PySPH and bench/hand/sph.cpp do); so does nautc. The
// array holds the same expression evaluated the same way at j (reals and ghosts), so the sums
// are bit-identical to computing it in the pair body; the same term read at i (`p[i] /
// rho[i]^2` beside `p[j] / rho[j]^2`) reads the array at i. In a pass that visits each pair
// once (half.cpp) the one-sided factors are also evaluated from the other end, so the i-only
// terms (`1 / rho[i]`) get arrays too.
#include <fmt/format.h>

#include <map>
#include <set>

#include "codegen/gen.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

namespace {

using ast::Expr;

// What an expression of a pair body reads.
constexpr unsigned reads_i = 1, reads_j = 2, reads_pair = 4;

/// reads_i / reads_j for particle values at i / j, reads_pair for whatever depends on the pair
/// itself or must stay where it is: r_ij, d_ij, n_ij, lets, rand, a reduction, a bare field.
unsigned reads(const ast::Program& p, const Expr& e) {
  using namespace ast;
  if (std::holds_alternative<NameRef>(e.node) || lower::is_qualified_name(p, e)) {
    const int s = lower::symbol_of(p, e);
    if (s < 0) return reads_pair;
    const Symbol& sym = p.symbols[s];
    switch (sym.kind) {
      case SymbolKind::const_:
      case SymbolKind::param:
      case SymbolKind::var:
      case SymbolKind::kernel:
      case SymbolKind::module:
        return 0;
      case SymbolKind::builtin:  // t, pi and the unit vectors; not r, id, gid, r_ij, d_ij, n_ij
        return sym.name == "t" || sym.name == "pi" || sym.name == "e_x" || sym.name == "e_y" ||
                       sym.name == "e_z"
                   ? 0
                   : reads_pair;
      default:
        return reads_pair;  // a let, or a field named without [i] / [j]
    }
  }
  if (const auto* r = std::get_if<PairRef>(&e.node)) {
    const int s = lower::symbol_of(p, e);
    if (!lower::is_particle_symbol(p, s)) return s < 0 ? reads_pair : 0;
    return r->side == Side::j ? reads_j : reads_i;
  }
  if (const auto* c = std::get_if<Call>(&e.node)) {
    if (c->kind == CallKind::pair || c->kind == CallKind::reduction || c->builtin == "rand" ||
        c->kind == CallKind::unresolved)
      return reads_pair;
  }
  unsigned m = 0;
  lower::for_each_child(e, [&](const Expr& x) { m |= reads(p, x); });
  return m;
}

/// True when the term costs more than the load that replaces it: a division, a power, a root
/// or another built-in beyond a few additions and multiplications.
bool costly(const Expr& e) {
  using namespace ast;
  static const std::set<std::string> cheap = {
      "min",       "max",   "abs",      "clamp", "emul", "dot",   "cross", "perp",  "outer",
      "transpose", "trace", "identity", "if",    "elem", "floor", "ceil",  "round", "sign"};
  if (const auto* b = std::get_if<Binary>(&e.node))
    if (b->op == BinaryOp::div || b->op == BinaryOp::pow) return true;
  if (const auto* c = std::get_if<Call>(&e.node))
    if (c->kind == CallKind::builtin && !cheap.count(c->builtin)) return true;
  bool any = false;
  lower::for_each_child(e, [&](const Expr& x) { any = any || costly(x); });
  return any;
}

/// A value the array can hold (not a boolean) and the emitter can replace at its root (not a
/// name, a literal, a component or a fn call, whose expansion is the candidate instead).
bool replaceable(const Expr& e) {
  using namespace ast;
  if (e.type.shape != Shape::scalar && e.type.shape != Shape::vector &&
      e.type.shape != Shape::matrix)
    return false;
  if (e.type.locality == Locality::constant) return false;
  if (std::holds_alternative<Member>(e.node) || std::holds_alternative<PairRef>(e.node) ||
      std::holds_alternative<NameRef>(e.node))
    return false;
  if (const auto* c = std::get_if<Call>(&e.node)) return c->kind == CallKind::builtin;
  return !std::holds_alternative<Unary>(e.node) || costly(e);
}

/// Collects the largest j-only costly terms of `e` (not their parts) into `out`; with `at_i`
/// also the i-only ones (a pass that visits each pair once evaluates them at j too).
void collect(const ast::Program& p, const Expr& e, bool at_i, std::vector<const Expr*>& out) {
  const unsigned r = replaceable(e) && costly(e) ? reads(p, e) : 0u;
  if (r == reads_j || (at_i && r == reads_i)) {
    out.push_back(&e);
    return;
  }
  lower::for_each_child(e, [&](const Expr& x) { collect(p, x, at_i, out); });
}

std::vector<PairInvariant> compute_invariants(const Gen& g, const lower::Loop& loop) {
  std::vector<PairInvariant> out;
  if (!g.opt.pair_invariants || loop.kind != lower::LoopKind::cells) return out;
  std::vector<const Expr*> terms;
  const bool half = !cell_half_splits(g, loop).empty();
  for (const auto& s : loop.sums) {
    const auto& in = g.p.pair_instances.at(s.instance);
    for (const auto& l : in.lets)
      if (l.value) collect(g.p, *l.value, half, terms);
    if (in.sum) collect(g.p, *in.sum, half, terms);
  }
  ExprContext at_j, at_i;
  at_j.where = at_i.where = ExprContext::Where::pair;
  at_i.swap_sides = true;
  std::set<std::string> seen;
  std::map<std::string, int> per_type;  // the passes share the arrays: t<type><k>
  for (const Expr* e : terms) {
    const bool swapped = reads(g.p, *e) == reads_i;  // its values at j: the term seen from j
    std::string text = g.ex.emit(*e, swapped ? at_i : at_j);
    if (!seen.insert(text).second) continue;
    PairInvariant v;
    v.type = g.ex.value_type(e->type);
    v.array = fmt::format("t{}{}",
                          v.type == "double" ? "d"
                          : v.type == "V"    ? "v"
                                             : "m",
                          per_type[v.type]++);
    v.at_j = std::move(text);
    v.at_i = g.ex.emit(*e, swapped ? at_j : at_i);
    v.local = fmt::format("T{}", out.size());
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

const std::vector<PairInvariant>& pair_invariants(const Gen& g, const lower::Loop& loop) {
  auto it = g.invariants.find(&loop);
  if (it == g.invariants.end()) it = g.invariants.emplace(&loop, compute_invariants(g, loop)).first;
  return it->second;
}

Cse emit_pair_invariants(Gen& g, const std::vector<PairInvariant>& inv) {
  Cse names;
  if (inv.empty()) return names;
  Writer& w = g.w;
  w.line(
      "// pair invariants: terms that read only j, once per particle (ghosts too), not per pair");
  w.line("const int n_all = static_cast<int>(P.r.size());");
  for (const auto& v : inv) w.line(fmt::format("S.{}.resize(n_all);", v.array));
  w.open("nrt::parallel_run(n_all > nrt::parallel_min, [&] {");
  w.directive("#pragma omp for schedule(static) nowait");
  w.open("for (int j = 0; j < n_all; ++j) {");
  for (const auto& v : inv) w.line(fmt::format("S.{}[j] = {};", v.array, v.at_j));
  w.close();
  w.close("});");
  for (const auto& v : inv) {
    w.line(fmt::format("const {}* const {} = S.{}.data();", v.type, v.local, v.array));
    names.names.emplace(v.at_j, v.local + "[j]");
    names.names.emplace(v.at_i, v.local + "[i]");
  }
  return names;
}

}  // namespace naut::codegen
