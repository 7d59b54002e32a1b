#pragma once
/// Source files and ranges. Every AST node and diagnostic carries a SourceRange into a file
/// owned by the SourceManager.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace naut {

/// 1-based line and column; `end_col` is one past the last column on `end_line`.
/// A default-constructed range (line 0) means "no location".
struct SourceRange {
  std::uint32_t file = 0;
  std::uint32_t line = 0, col = 0;
  std::uint32_t end_line = 0, end_col = 0;
  bool valid() const { return line != 0; }
  /// The smallest range covering both.
  static SourceRange span(const SourceRange& a, const SourceRange& b);
};

struct SourceFile {
  std::string path;  ///< as shown in diagnostics
  std::string text;
  std::vector<std::size_t> line_starts;
};

class SourceManager {
 public:
  /// Adds a file with its text; returns its id (ids start at 1; 0 is "no file").
  std::uint32_t add(std::string path, std::string text);
  const SourceFile& file(std::uint32_t id) const;
  /// Line `line` (1-based) of file `id` without its newline; empty when out of range.
  std::string_view line_text(std::uint32_t id, std::uint32_t line) const;
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
};

}  // namespace naut
