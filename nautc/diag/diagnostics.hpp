#pragma once
/// The one diagnostic sink every stage reports to. Stages keep going after an error and
/// never throw for a user mistake; internal errors are asserts ("internal compiler error").
#include <iosfwd>
#include <string>
#include <vector>

#include "diag/source.hpp"

namespace naut {

enum class Severity { note, warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceRange range;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(const SourceManager& sources) : sources_(&sources) {}

  void error(SourceRange range, std::string message);
  void warning(SourceRange range, std::string message);
  void note(SourceRange range, std::string message);
  /// An error with no source location (a missing file, say): printed as `nautc: error: …`
  /// or `PATH: error: …` when `path` is given.
  void error_at_file(const std::string& path, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  int error_count() const { return error_count_; }
  int warning_count() const { return warning_count_; }
  const std::vector<Diagnostic>& all() const { return diags_; }
  /// Stop reporting after this many errors (a note says so). Default 100.
  void set_error_limit(int n) { error_limit_ = n; }
  bool at_limit() const { return error_count_ >= error_limit_; }

  /// All diagnostics in the order reported (notes stay after the diagnostic they belong to):
  /// `path:LINE:COL: error: MESSAGE`, the source line, and a caret line `^~~~` under the range.
  std::string render() const;
  void print(std::ostream& out) const;
  const SourceManager& sources() const { return *sources_; }

 private:
  void add(Severity s, SourceRange range, std::string message);
  std::string render_one(const Diagnostic& d) const;

  const SourceManager* sources_;
  std::vector<Diagnostic> diags_;
  int error_count_ = 0, warning_count_ = 0, error_limit_ = 100;
  bool limit_noted_ = false;
};

}  // namespace naut
