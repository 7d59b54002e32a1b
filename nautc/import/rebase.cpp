#include "import/rebase.hpp"

#include <filesystem>
#include <system_error>

namespace naut {

namespace {

namespace fs = std::filesystem;

fs::path folder_of(const std::string& file) {
  std::error_code ec;
  fs::path abs = fs::absolute(fs::path(file), ec).parent_path();
  fs::path canon = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : canon;
}

// The path to write for `path` (relative to `from`) so that it resolves from `to`.
std::string rebased(const std::string& path, const fs::path& from, const fs::path& to) {
  fs::path p(path);
  if (p.empty() || p.is_absolute() || from == to) return path;
  fs::path target = (from / p).lexically_normal();
  fs::path rel = target.lexically_relative(to);
  return rel.empty() ? target.string() : rel.generic_string();
}

void add_to_report_block(ast::Module& module, const std::string& line) {
  if (module.items.empty()) return;
  auto& comments = module.items.front().comments;
  for (const auto& c : comments)
    if (c.find("Import report:") != std::string::npos) {
      comments.push_back(line);
      return;
    }
}

}  // namespace

void rebase_file_names(ast::Module& module, const std::string& xml_path,
                       const std::string& ntl_path, ImportReport& report) {
  const fs::path from = folder_of(xml_path);
  const fs::path to = folder_of(ntl_path);
  for (auto& item : module.items) {
    auto* p = std::get_if<ast::ParticlesDecl>(&item.node);
    if (p == nullptr || p->path.empty()) continue;
    std::string now = rebased(p->path, from, to);
    if (now == p->path) continue;
    const std::uint32_t line = p->path_range.line;
    std::string text = "file `" + p->path + "` is written as `" + now +
                       "`: file names in a .ntl resolve relative to the .ntl, which is not in "
                       "the XML's folder";
    add_to_report_block(module, "  line " + std::to_string(line) + ": " + text);
    report.entries.push_back({line, std::move(text)});
    p->path = std::move(now);
  }
}

}  // namespace naut
