#include "sema/context.hpp"

#include <algorithm>
#include <tuple>

#include "sema/kernels.hpp"

namespace naut::sema {

namespace {
std::string key(char kind, SourceRange r, const std::string& message) {
  return std::string(1, kind) + std::to_string(r.file) + ":" + std::to_string(r.line) + ":" +
         std::to_string(r.col) + ":" + std::to_string(r.end_line) + ":" +
         std::to_string(r.end_col) + ":" + message;
}
bool before(std::uint32_t l1, std::uint32_t c1, std::uint32_t l2, std::uint32_t c2) {
  return l1 < l2 || (l1 == l2 && c1 < c2);
}

/// Whether `r` lies within `outer` (same file, start and end inside).
bool inside(SourceRange r, SourceRange outer) {
  return r.file == outer.file && !before(r.line, r.col, outer.line, outer.col) &&
         !before(outer.end_line, outer.end_col, r.end_line, r.end_col);
}

}  // namespace

bool Context::add(Severity s, SourceRange range, const std::string& message) {
  if (!reported_.insert(key(s == Severity::error ? 'e' : 'w', range, message)).second) return false;
  Pending p;
  p.severity = s;
  p.range = range;
  p.message = message;
  if (!calls_.empty() && !inside(range, calls_.back().first))
    p.call.emplace(calls_.back().first, "in the call of '" + calls_.back().second + "' here");
  pending_.push_back(std::move(p));
  return true;
}

bool Context::has_errors() const {
  if (diags.has_errors()) return true;
  for (const Pending& p : pending_)
    if (p.severity == Severity::error) return true;
  return false;
}

bool Context::error(SourceRange range, const std::string& message) {
  return add(Severity::error, range, message);
}

bool Context::warning(SourceRange range, const std::string& message) {
  return add(Severity::warning, range, message);
}

void Context::note(SourceRange range, const std::string& message) {
  if (!pending_.empty()) pending_.back().notes.emplace_back(range, message);
}

void Context::error_at_file(const std::string& path, const std::string& message) {
  if (!reported_.insert("f" + path + ":" + message).second) return;
  Pending p;
  p.file = path;
  p.message = message;
  pending_.push_back(std::move(p));
}

void Context::flush() {
  auto order = [](const Pending& p) {
    const bool located = p.file.empty() && p.range.valid();
    return std::make_tuple(located ? 0 : 1, p.range.file, p.range.line, p.range.col);
  };
  std::stable_sort(pending_.begin(), pending_.end(),
                   [&](const Pending& a, const Pending& b) { return order(a) < order(b); });
  for (const auto& p : pending_) {
    if (p.severity == Severity::error && diags.at_limit()) {
      diags.error(p.range, p.message);  // records the "too many errors" note once
      continue;
    }
    if (!p.file.empty())
      diags.error_at_file(p.file, p.message);
    else if (p.severity == Severity::error)
      diags.error(p.range, p.message);
    else
      diags.warning(p.range, p.message);
    for (const auto& [r, m] : p.notes) diags.note(r, m);
    if (p.call) diags.note(p.call->first, p.call->second);
  }
  pending_.clear();
}

int Context::add_symbol(ast::Symbol symbol, int module, int order) {
  program.symbols.push_back(std::move(symbol));
  SymbolInfo si;
  si.module = module;
  si.order = order;
  info.push_back(si);
  return static_cast<int>(program.symbols.size()) - 1;
}

int Context::kernel_symbol(const std::string& name) {
  if (auto it = kernels_.find(name); it != kernels_.end()) return it->second;
  auto k = find_kernel(name, dim);
  if (!k) return -1;
  ast::Symbol s;
  s.name = name;
  s.kind = ast::SymbolKind::kernel;
  s.type = Type::scalar(Locality::constant);
  ast::ConstValue v;
  v.type = s.type;
  v.v[0] = kernel_id(*k);
  s.value = v;
  const int index = add_symbol(std::move(s), -1, -1);
  info[static_cast<std::size_t>(index)].state = SymbolInfo::State::typed;
  info[static_cast<std::size_t>(index)].fold_done = true;
  kernels_.emplace(name, index);
  return index;
}

const std::string& Context::case_path() const {
  return sources.file(program.modules.front().file).path;
}

SourceRange Context::item_range(const void* node) const {
  for (const auto& item : program.modules.front().items) {
    const void* p = std::visit([](const auto& n) -> const void* { return &n; }, item.node);
    if (p == node) return item.range;
  }
  return {};
}

}  // namespace naut::sema
