#include "sema/passes/load_modules.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "parse/parse.hpp"

namespace naut::sema {

namespace {

std::string join(const std::string& dir, const std::string& file) {
  if (dir.empty()) return file;
  return (std::filesystem::path(dir) / file).string();
}

std::optional<std::string> read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Loader {
 public:
  explicit Loader(Context& ctx) : ctx_(ctx) {}

  void visit(int m) {
    stack_.push_back(m);
    // Items are read by index: loading appends to program.modules.
    const std::size_t count = ctx_.program.modules[static_cast<std::size_t>(m)].items.size();
    for (std::size_t k = 0; k < count; ++k) {
      const auto& item = ctx_.program.modules[static_cast<std::size_t>(m)].items[k];
      auto* use = std::get_if<ast::Use>(&item.node);
      if (!use) continue;
      const ast::Ident ident = use->module;
      const int target = find_or_load(ident);
      if (target < 0) {
        ctx_.scopes[static_cast<std::size_t>(m)].failed_uses.insert(ident.name);
        continue;
      }
      auto& uses = ctx_.scopes[static_cast<std::size_t>(m)].uses;
      if (std::find(uses.begin(), uses.end(), target) != uses.end()) {
        ctx_.warning(ident.range, "module '" + ident.name + "' is already used");
        continue;
      }
      uses.push_back(target);
    }
    stack_.pop_back();
  }

 private:
  int find_or_load(const ast::Ident& ident) {
    if (auto it = loaded_.find(ident.name); it != loaded_.end()) {
      if (std::find(stack_.begin(), stack_.end(), it->second) == stack_.end()) return it->second;
      report_cycle(ident, it->second);
      return -1;
    }
    std::vector<std::string> dirs{ctx_.opts.case_dir};
    dirs.insert(dirs.end(), ctx_.opts.module_dirs.begin(), ctx_.opts.module_dirs.end());
    std::vector<std::string> tried;
    for (const auto& dir : dirs) {
      const std::string path = join(dir, ident.name + ".ntl");
      if (is_case_file(path)) continue;  // a case named like a module uses the module
      tried.push_back(path);
      if (auto text = read_file(path)) return load(ident.name, path, std::move(*text));
    }
    std::string list;
    for (std::size_t k = 0; k < tried.size(); ++k)
      list += (k == 0 ? "" : k + 1 == tried.size() ? " and " : ", ") + tried[k];
    ctx_.error(ident.range, "cannot find module '" + ident.name + "' (looked for " + list + ")");
    return -1;
  }

  bool is_case_file(const std::string& path) const {
    std::error_code ec;
    const std::string& case_path = ctx_.case_path();
    return std::filesystem::exists(path, ec) && std::filesystem::exists(case_path, ec) &&
           std::filesystem::equivalent(path, case_path, ec);
  }

  int load(const std::string& name, const std::string& path, std::string text) {
    const std::uint32_t file = ctx_.sources.add(path, std::move(text));
    ast::Module module = parse_module(file, ctx_.diags);
    module.name = name;
    module.file = file;
    ctx_.program.modules.push_back(std::move(module));
    const int index = static_cast<int>(ctx_.program.modules.size()) - 1;
    Scope scope;
    scope.name = name;
    ctx_.scopes.push_back(std::move(scope));
    loaded_.emplace(name, index);
    visit(index);
    return index;
  }

  void report_cycle(const ast::Ident& ident, int target) {
    std::string chain;
    bool on = false;
    for (int m : stack_) {
      on = on || m == target;
      if (on) chain += (chain.empty() ? "'" : ", which uses '") + ctx_.scope(m).name + "'";
    }
    chain += ", which uses '" + ident.name + "' again";
    ctx_.error(ident.range, "modules use each other in a cycle: " + chain);
  }

  Context& ctx_;
  std::vector<int> stack_;
  std::map<std::string, int> loaded_;
};

}  // namespace

void load_modules(Context& ctx) {
  ctx.scopes.clear();
  ctx.scopes.emplace_back();
  Loader(ctx).visit(0);
}

}  // namespace naut::sema
