#include "sema/passes/usage.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <variant>
#include <vector>

#include "sema/evaluate.hpp"
#include "sema/lookup.hpp"
#include "sema/walk.hpp"

namespace naut::sema {
namespace {

/// Whether field `s` starts at zero on every particle: no initial value, or one that folds to
/// all-zero components.
bool starts_at_zero(Context& ctx, const ast::Symbol& s) {
  if (!s.init) return true;
  if (!s.init->type.known() || s.init->type.locality != Locality::constant) return false;
  const auto v = evaluate(ctx, *s.init);
  if (!v) return false;
  const int n = v->type.components();
  return std::all_of(v->v.begin(), v->v.begin() + n, [](double x) { return x == 0.0; });
}

/// Whether some particle set loads field values from a file (a snapshot).
bool loads_fields(const Context& ctx) {
  return std::any_of(
      ctx.program.particle_sets.begin(), ctx.program.particle_sets.end(),
      [](const ast::ParticlesDecl* p) { return p && p->source == ast::SetSource::snapshot; });
}

/// Counts, per symbol, the case's own reads of it other than as a whole argument of a pair or
/// fn call (an interaction's input the case may leave at zero on purpose, such as DEM's angular
/// velocity when rotation is not integrated).
class ReadCounter {
 public:
  explicit ReadCounter(const Context& ctx) : reads(ctx.program.symbols.size(), 0) {}

  void count(const ast::Expr* e) {
    if (!e) return;
    if (auto* n = std::get_if<ast::NameRef>(&e->node)) return add(n->symbol);
    if (auto* r = std::get_if<ast::PairRef>(&e->node)) return add(r->symbol);
    if (auto* c = std::get_if<ast::Call>(&e->node); c && interaction_call(*c)) {
      for (const auto& a : c->args)
        if (a && !std::holds_alternative<ast::NameRef>(a->node)) count(a.get());
      return;
    }
    for_each_child(*e, [&](const ast::Expr& child) { count(&child); });
  }
  void count_items(const ast::Module& m);

  std::vector<int> reads;

 private:
  void add(int symbol) {
    if (symbol >= 0 && static_cast<std::size_t>(symbol) < reads.size())
      ++reads[static_cast<std::size_t>(symbol)];
  }
  static bool interaction_call(const ast::Call& c) {
    return c.target >= 0 && (c.kind == ast::CallKind::pair || c.kind == ast::CallKind::function);
  }
};

void ReadCounter::count_items(const ast::Module& m) {
  for (const ast::Item& it : m.items)
    std::visit(
        [&](const auto& n) {
          using N = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<N, ast::GlobalDecl>) {
            for (const auto& b : n.items) count(b.value.get());
          } else if constexpr (std::is_same_v<N, ast::FieldDecl>) {
            count(n.init.get());
          } else if constexpr (std::is_same_v<N, ast::FnDecl>) {
            count(n.body.get());
          } else if constexpr (std::is_same_v<N, ast::PairDecl>) {
            count(n.within.get());
            for (const auto& l : n.lets) count(l.value.get());
            count(n.sum.get());
            count(n.plus.get());
          } else if constexpr (std::is_same_v<N, ast::StepDecl>) {
            for (const auto& e : n.equations) {
              count(e.rhs.get());
              count(e.where.get());
            }
          } else if constexpr (std::is_same_v<N, ast::OutputDecl>) {
            count(n.every.get());
          }
        },
        it.node);
}

void check_symbols(Context& ctx) {
  using ast::SymbolKind;
  // With errors an equation that would write a field may be the one that failed: no guessing.
  const bool zero_check = !loads_fields(ctx) && !ctx.has_errors();
  ReadCounter reads(ctx);
  if (!ctx.program.modules.empty()) reads.count_items(ctx.program.modules[0]);
  for (std::size_t k = 0; k < ctx.program.symbols.size(); ++k) {
    const ast::Symbol& s = ctx.program.symbols[k];
    if (ctx.info[k].module != 0 || s.implicit) continue;
    if (s.used) {
      if (s.kind == SymbolKind::field && !s.written && zero_check && reads.reads[k] > 0 &&
          starts_at_zero(ctx, s))
        ctx.warning(s.decl, "field '" + s.name +
                                "' is read but never written, so it is 0 on every particle all "
                                "run long (give it an equation or a non-zero initial value, or "
                                "use a constant if 0 is meant)");
      continue;
    }
    if (s.kind == SymbolKind::field && !s.written)
      ctx.warning(s.decl, "field '" + s.name + "' is never used (never read or written)");
    else if ((s.kind == SymbolKind::const_ || s.kind == SymbolKind::param) ||
             (s.kind == SymbolKind::var && !s.written && s.name != "dt"))
      ctx.warning(s.decl, kind_word(s) + " '" + s.name + "' is never used");
  }
}

/// A case's own `var dt` that folds to a value <= 0 (or not finite) and that no equation
/// writes can never advance: an error at its declaration rather than a failed run.
void check_dt(Context& ctx) {
  for (std::size_t k = 0; k < ctx.program.symbols.size(); ++k) {
    const ast::Symbol& s = ctx.program.symbols[k];
    if (ctx.info[k].module != 0 || s.name != "dt" || s.implicit || s.kind != ast::SymbolKind::var ||
        s.written || !s.init)
      continue;
    if (!s.init->type.known() || s.init->type.locality != Locality::constant ||
        s.init->type.shape != Shape::scalar)
      continue;
    const auto v = evaluate(ctx, *s.init);
    if (!v || (std::isfinite(v->v[0]) && v->v[0] > 0.0)) continue;
    std::ostringstream value;
    value << v->v[0];
    ctx.error(s.init->range, "dt is " + value.str() +
                                 " and no equation changes it: time could not advance (give dt "
                                 "a positive value)");
  }
}

}  // namespace

void check_usage(Context& ctx) {
  check_symbols(ctx);
  check_dt(ctx);
  for (std::size_t k = 0; k < ctx.program.functions.size(); ++k)
    if (ctx.function_module[k] == 0 && !ctx.function_used[k])
      ctx.warning(ctx.program.functions[k]->name.range,
                  "function '" + ctx.program.functions[k]->name.name + "' is never called");
  for (std::size_t k = 0; k < ctx.program.pairs.size(); ++k)
    if (ctx.pair_module[k] == 0 && !ctx.pair_used[k])
      ctx.warning(ctx.program.pairs[k]->name.range,
                  "pair interaction '" + ctx.program.pairs[k]->name.name + "' is never called");
}

}  // namespace naut::sema
