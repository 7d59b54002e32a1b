#include "diag/diagnostics.hpp"

#include <algorithm>
#include <ostream>

namespace naut {

void Diagnostics::add(Severity s, SourceRange range, std::string message) {
  if (s == Severity::error) {
    if (error_count_ >= error_limit_) {
      if (!limit_noted_) {
        limit_noted_ = true;
        diags_.push_back({Severity::note, {}, "too many errors; stopping here"});
      }
      return;
    }
    ++error_count_;
  } else if (s == Severity::warning) {
    ++warning_count_;
  }
  diags_.push_back({s, range, std::move(message)});
}

void Diagnostics::error(SourceRange r, std::string m) {
  add(Severity::error, r, std::move(m));
}
void Diagnostics::warning(SourceRange r, std::string m) {
  add(Severity::warning, r, std::move(m));
}
void Diagnostics::note(SourceRange r, std::string m) {
  add(Severity::note, r, std::move(m));
}

void Diagnostics::error_at_file(const std::string& path, std::string message) {
  add(Severity::error, {}, (path.empty() ? "nautc" : path) + "\x1f" + std::move(message));
}

static const char* severity_word(Severity s) {
  switch (s) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    default:
      return "note";
  }
}

// Expands tabs to single spaces so the caret lines up with the printed line.
static std::string printable(std::string_view line) {
  std::string out(line);
  std::replace(out.begin(), out.end(), '\t', ' ');
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return out;
}

std::string Diagnostics::render_one(const Diagnostic& d) const {
  std::string out;
  const std::string word = severity_word(d.severity);
  if (!d.range.valid() || d.range.file == 0 || d.range.file > sources_->size()) {
    auto sep = d.message.find('\x1f');
    if (sep != std::string::npos)
      return d.message.substr(0, sep) + ": " + word + ": " + d.message.substr(sep + 1) + "\n";
    return "nautc: " + word + ": " + d.message + "\n";
  }
  const SourceFile& f = sources_->file(d.range.file);
  out += f.path + ":" + std::to_string(d.range.line) + ":" + std::to_string(d.range.col) + ": " +
         word + ": " + d.message + "\n";
  std::string line = printable(sources_->line_text(d.range.file, d.range.line));
  if (line.size() > 300) line.resize(300);
  out += "  " + line + "\n";
  std::uint32_t col = std::max<std::uint32_t>(d.range.col, 1);
  std::uint32_t end = d.range.end_line == d.range.line ? d.range.end_col : line.size() + 1;
  if (end <= col) end = col + 1;
  if (col > line.size() + 1) col = line.size() + 1;
  if (end > line.size() + 2) end = line.size() + 2;
  out += "  " + std::string(col - 1, ' ') + "^";
  if (end > col + 1) out += std::string(end - col - 1, '~');
  out += "\n";
  return out;
}

std::string Diagnostics::render() const {
  std::string out;
  for (const auto& d : diags_) out += render_one(d);
  return out;
}

void Diagnostics::print(std::ostream& out) const {
  out << render();
}

}  // namespace naut
