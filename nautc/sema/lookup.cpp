#include "sema/lookup.hpp"

#include <algorithm>

#include "sema/builtins.hpp"
#include "sema/kernels.hpp"

namespace naut::sema {

namespace {

bool is_value(EntityKind k) {
  return k == EntityKind::symbol || k == EntityKind::function || k == EntityKind::pair;
}

Lookup qualified(const Context& ctx, int m, const std::string& name, std::size_t dot) {
  Lookup out;
  const int u = used_module(ctx, m, std::string_view(name).substr(0, dot));
  if (u < 0) return out;
  const auto& names = ctx.scope(u).names;
  auto it = names.find(name.substr(dot + 1));
  if (it != names.end() && is_value(it->second.kind)) out.entity = it->second;
  return out;
}

}  // namespace

int used_module(const Context& ctx, int m, std::string_view name) {
  for (int u : ctx.scope(m).uses)
    if (ctx.scope(u).name == name) return u;
  return -1;
}

Lookup lookup_name(Context& ctx, int m, const std::string& name) {
  if (auto dot = name.find('.'); dot != std::string::npos) return qualified(ctx, m, name, dot);
  Lookup out;
  const auto& own = ctx.scope(m).names;
  if (auto it = own.find(name); it != own.end()) {
    out.entity = it->second;
    return out;
  }
  if (auto it = ctx.builtins.find(name); it != ctx.builtins.end()) {
    out.entity = {EntityKind::symbol, it->second, {}};
    return out;
  }
  if (int k = ctx.kernel_symbol(name); k >= 0) {
    out.entity = {EntityKind::symbol, k, {}};
    return out;
  }
  for (int u : ctx.scope(m).uses) {
    const auto& names = ctx.scope(u).names;
    auto it = names.find(name);
    if (it == names.end() || !is_value(it->second.kind)) continue;
    if (out.ambiguous.empty()) out.entity = it->second;
    out.ambiguous.push_back(ctx.scope(u).name + "." + name);
  }
  if (out.ambiguous.size() > 1)
    out.entity = {};
  else
    out.ambiguous.clear();
  return out;
}

std::vector<std::string> visible_names(const Context& ctx, int m, bool functions) {
  std::vector<std::string> out;
  auto wanted = [&](EntityKind k) {
    return functions ? (k == EntityKind::function || k == EntityKind::pair)
                     : k == EntityKind::symbol;
  };
  for (const auto& [n, e] : ctx.scope(m).names)
    if (wanted(e.kind)) out.push_back(n);
  for (int u : ctx.scope(m).uses)
    for (const auto& [n, e] : ctx.scope(u).names)
      if (wanted(e.kind)) {
        out.push_back(n);
        out.push_back(ctx.scope(u).name + "." + n);
      }
  if (functions) {
    for (const auto& b : builtin_table()) out.emplace_back(b.name);
  } else {
    for (const auto& [n, k] : ctx.builtins) out.push_back(n);
    for (const auto& k : kernel_names()) out.push_back(k);
  }
  return out;
}

int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const int len = static_cast<int>(name.size());
  const int limit = std::clamp(len / 3, 1, 3);
  int best = limit + 1;
  std::string choice;
  for (const auto& c : candidates) {
    if (c == name) continue;
    const int d = edit_distance(name, c);
    if (d >= len) continue;
    if (d < best || (d == best && c < choice)) {
      best = d;
      choice = c;
    }
  }
  return choice.empty() ? "" : "; did you mean '" + choice + "'?";
}

bool is_per_particle_leaf(const ast::Symbol& s) {
  return s.kind == ast::SymbolKind::field ||
         (s.kind == ast::SymbolKind::builtin && s.type.locality == Locality::per_particle);
}

bool is_pair_quantity(const ast::Symbol& s) {
  return s.kind == ast::SymbolKind::let ||
         (s.kind == ast::SymbolKind::builtin && s.type.locality == Locality::pair);
}

std::string kind_word(const ast::Symbol& s) {
  switch (s.kind) {
    case ast::SymbolKind::const_:
      return "const";
    case ast::SymbolKind::param:
      return "param";
    case ast::SymbolKind::var:
      return "var";
    case ast::SymbolKind::field:
      return "field";
    case ast::SymbolKind::kernel:
      return "kernel name";
    case ast::SymbolKind::let:
      return "let";
    case ast::SymbolKind::module:
      return "module";
    default:
      return "built-in";
  }
}

std::string describe(const ast::Symbol& s) {
  return kind_word(s) + " '" + s.name + "'";
}

}  // namespace naut::sema
