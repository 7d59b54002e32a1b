#include "sema/passes/usage.hpp"

#include "sema/lookup.hpp"

namespace naut::sema {

void check_usage(Context& ctx) {
  using ast::SymbolKind;
  for (std::size_t k = 0; k < ctx.program.symbols.size(); ++k) {
    const ast::Symbol& s = ctx.program.symbols[k];
    if (ctx.info[k].module != 0 || s.implicit || s.used) continue;
    if (s.kind == SymbolKind::field && !s.written)
      ctx.warning(s.decl, "field '" + s.name + "' is never used (never read or written)");
    else if ((s.kind == SymbolKind::const_ || s.kind == SymbolKind::param) ||
             (s.kind == SymbolKind::var && !s.written && s.name != "dt"))
      ctx.warning(s.decl, kind_word(s) + " '" + s.name + "' is never used");
  }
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
