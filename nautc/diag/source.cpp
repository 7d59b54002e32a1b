#include "diag/source.hpp"

#include <algorithm>
#include <cassert>

namespace naut {

SourceRange SourceRange::span(const SourceRange& a, const SourceRange& b) {
  if (!a.valid()) return b;
  if (!b.valid()) return a;
  SourceRange r = a;
  if (b.line < r.line || (b.line == r.line && b.col < r.col)) {
    r.line = b.line;
    r.col = b.col;
  }
  if (b.end_line > r.end_line || (b.end_line == r.end_line && b.end_col > r.end_col)) {
    r.end_line = b.end_line;
    r.end_col = b.end_col;
  }
  return r;
}

std::uint32_t SourceManager::add(std::string path, std::string text) {
  SourceFile f{std::move(path), std::move(text), {0}};
  for (std::size_t k = 0; k < f.text.size(); ++k)
    if (f.text[k] == '\n') f.line_starts.push_back(k + 1);
  files_.push_back(std::move(f));
  return static_cast<std::uint32_t>(files_.size());
}

const SourceFile& SourceManager::file(std::uint32_t id) const {
  assert(id >= 1 && id <= files_.size() && "internal compiler error: bad file id");
  return files_[id - 1];
}

std::string_view SourceManager::line_text(std::uint32_t id, std::uint32_t line) const {
  if (id < 1 || id > files_.size()) return {};
  const SourceFile& f = files_[id - 1];
  if (line < 1 || line > f.line_starts.size()) return {};
  std::size_t begin = f.line_starts[line - 1];
  std::size_t end = line < f.line_starts.size() ? f.line_starts[line] - 1 : f.text.size();
  std::string_view s(f.text);
  s = s.substr(begin, end - begin);
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

}  // namespace naut
