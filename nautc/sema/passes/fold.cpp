#include "sema/passes/fold.hpp"

#include "sema/evaluate.hpp"

namespace naut::sema {

void fold_constants(Context& ctx) {
  for (std::size_t k = 0; k < ctx.program.symbols.size(); ++k) {
    ast::Symbol& s = ctx.program.symbols[k];
    if (!s.init || !s.init->type.known()) continue;
    const Locality l = s.init->type.locality;
    if (s.kind == ast::SymbolKind::const_ && l == Locality::constant) {
      fold_symbol(ctx, static_cast<int>(k), EvalOptions{true, false});
    } else if (s.kind == ast::SymbolKind::param && l <= Locality::param) {
      fold_symbol(ctx, static_cast<int>(k), EvalOptions{true, true});
    } else if (s.kind == ast::SymbolKind::var && l <= Locality::param) {
      if (auto v = evaluate(ctx, *s.init, EvalOptions{true, true})) {
        v->type.locality = Locality::global;
        s.value = v;
      }
    }
  }
}

}  // namespace naut::sema
