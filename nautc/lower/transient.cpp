#include "lower/transient.hpp"

#include <set>

#include "lower/walk.hpp"

namespace naut::lower {
namespace {

/// Every per-particle symbol `e` reads, pair bodies included (at i and at j alike).
void collect(const ast::Program& p, const ast::Expr& e, std::set<int>& reads) {
  if (std::holds_alternative<ast::NameRef>(e.node) ||
      std::holds_alternative<ast::PairRef>(e.node) || is_qualified_name(p, e)) {
    const int s = symbol_of(p, e);
    if (is_particle_symbol(p, s)) reads.insert(s);
    return;
  }
  if (const auto* c = std::get_if<ast::Call>(&e.node); c && c->kind == ast::CallKind::pair) {
    if (c->instance < 0 || c->instance >= static_cast<int>(p.pair_instances.size())) return;
    const ast::PairInstance& inst = p.pair_instances[c->instance];
    for (const auto& l : inst.lets)
      if (l.value) collect(p, *l.value, reads);
    for (const ast::Expr* x : {inst.within.get(), inst.sum.get(), inst.plus.get()})
      if (x) collect(p, *x, reads);
    return;
  }
  for_each_child(e, [&](const ast::Expr& ch) { collect(p, ch, reads); });
}

}  // namespace

std::vector<int> transient_fields(const ast::Program& p, const std::vector<int>& history) {
  if (!p.step) return {};
  std::set<int> read_first;  // read (or kept at some particles) before any full assignment
  if (p.output && p.output->every) collect(p, *p.output->every, read_first);
  read_first.insert(history.begin(), history.end());
  std::set<int> written;
  for (const ast::Equation& eq : p.step->equations) {
    std::set<int> reads;
    if (eq.rhs) collect(p, *eq.rhs, reads);
    if (eq.where) collect(p, *eq.where, reads);
    const int target = p.find(eq.lhs.name);
    if (eq.where && target >= 0) reads.insert(target);  // the other particles keep their value
    for (int s : reads)
      if (!written.count(s)) read_first.insert(s);
    if (target >= 0 && !eq.where && p.symbols[target].kind == ast::SymbolKind::field &&
        !read_first.count(target))
      written.insert(target);
  }
  return {written.begin(), written.end()};
}

}  // namespace naut::lower
