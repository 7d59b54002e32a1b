#include "sema/passes/kinds.hpp"

#include <map>

#include "sema/lookup.hpp"

namespace naut::sema {

namespace {

using ast::SymbolKind;

std::string why_not(const ast::Symbol& s) {
  if (s.name.find('.') != std::string::npos)
    return "cannot assign to '" + s.name + "': it is a " + kind_word(s) + " of module '" +
           s.name.substr(0, s.name.find('.')) + "'";
  switch (s.kind) {
    case SymbolKind::const_:
      return "cannot assign to const '" + s.name + "'; declare it with 'var' to change it";
    case SymbolKind::param:
      return "cannot assign to param '" + s.name +
             "': params are fixed during a run; declare it with 'var' to change it";
    case SymbolKind::kernel:
      return "cannot assign to kernel name '" + s.name + "'";
    default:
      break;
  }
  if (s.name == "t") return "cannot assign to 't': the runtime advances the time";
  return "cannot assign to built-in '" + s.name + "'; only fields, vars, r and dt can be assigned";
}

int lhs_symbol(Context& ctx, const ast::Ident& lhs) {
  Lookup l = lookup_name(ctx, 0, lhs.name);
  if (l.entity.kind == EntityKind::none) {
    auto candidates = visible_names(ctx, 0, false);
    ctx.error(lhs.range, "unknown name '" + lhs.name + "'" + did_you_mean(lhs.name, candidates));
    return -1;
  }
  if (l.entity.kind != EntityKind::symbol) {
    ctx.error(lhs.range,
              "cannot assign to '" + lhs.name + "': only fields, vars, r and dt can be assigned");
    return -1;
  }
  const int k = l.entity.index;
  ast::Symbol& s = ctx.program.symbols[static_cast<std::size_t>(k)];
  const bool ok = s.kind == SymbolKind::field || s.kind == SymbolKind::var || s.name == "r";
  if (!ok || s.name.find('.') != std::string::npos) {
    if (ctx.error(lhs.range, why_not(s)) && s.decl.valid())
      ctx.note(s.decl, "'" + s.name + "' is declared here");
    return -1;
  }
  s.written = true;
  return k;
}

}  // namespace

void check_kinds(Context& ctx) {
  ctx.equation_lhs.clear();
  if (!ctx.program.step) return;
  std::map<std::string, SourceRange> names;
  for (const auto& eq : ctx.program.step->equations) {
    ctx.equation_lhs.push_back(lhs_symbol(ctx, eq.lhs));
    if (!eq.name) continue;
    auto [it, fresh] = names.emplace(eq.name->name, eq.name->range);
    if (!fresh && ctx.error(eq.name->range, "two equations are named '" + eq.name->name + "'"))
      ctx.note(it->second, "the first one is here");
  }
}

}  // namespace naut::sema
