#pragma once
/// An indenting line writer for generated C++ (internal to codegen).
#include <string>
#include <string_view>

namespace naut::codegen {

class Writer {
 public:
  /// One line at the current indentation (an empty `text` gives an empty line).
  void line(std::string_view text) {
    if (!text.empty()) out_.append(static_cast<std::size_t>(indent_) * 2, ' ');
    out_.append(text);
    out_.push_back('\n');
  }
  /// A preprocessor line (#pragma, #line): always at column 0.
  void directive(std::string_view text) {
    out_.append(text);
    out_.push_back('\n');
  }
  /// `text` then indent (e.g. "for (...) {").
  void open(std::string_view text) {
    line(text);
    ++indent_;
  }
  /// Dedent then `text` (e.g. "}").
  void close(std::string_view text = "}") {
    --indent_;
    line(text);
  }
  void blank() {
    if (!out_.empty() && out_.size() >= 2 && out_[out_.size() - 2] == '\n') return;
    out_.push_back('\n');
  }
  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
  int indent_ = 0;
};

/// User text for a `//` comment: printable ASCII only, no backslash (a trailing one would
/// splice the next line into the comment), at most `max` characters.
std::string comment_text(std::string_view s, std::size_t max = 96);

}  // namespace naut::codegen
