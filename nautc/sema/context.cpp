#include "sema/context.hpp"

#include "sema/kernels.hpp"

namespace naut::sema {

namespace {
std::string key(char kind, SourceRange r, const std::string& message) {
  return std::string(1, kind) + std::to_string(r.file) + ":" + std::to_string(r.line) + ":" +
         std::to_string(r.col) + ":" + std::to_string(r.end_line) + ":" +
         std::to_string(r.end_col) + ":" + message;
}
}  // namespace

bool Context::error(SourceRange range, const std::string& message) {
  if (!reported_.insert(key('e', range, message)).second) return false;
  const bool limited = diags.at_limit();
  diags.error(range, message);
  return !limited;
}

bool Context::warning(SourceRange range, const std::string& message) {
  if (!reported_.insert(key('w', range, message)).second) return false;
  diags.warning(range, message);
  return true;
}

void Context::note(SourceRange range, const std::string& message) { diags.note(range, message); }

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
