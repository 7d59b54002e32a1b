#pragma once
/// Internal to the parse stage (no ANTLR here): the token array shared by the lexer, the
/// pre-scan, the parser driver and the AST builder, and the diagnostics collected on the way.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostics.hpp"
#include "parse/parse.hpp"

namespace naut::parse_detail {

constexpr int tok_eof = -1;

/// One token of the file, in a compact form (the ANTLR tokens are dropped after lexing).
struct Tok {
  int type = tok_eof;                 ///< NtlLexer token type, or tok_eof
  std::uint32_t start = 0, stop = 0;  ///< byte offsets [start, stop)
  std::uint32_t line = 1, col = 1;    ///< 1-based
  std::uint32_t end_line = 1, end_col = 1;
  std::int32_t bracket = -1;  ///< index of the innermost open `(` or `[` around it, -1 if none
  std::int32_t brace = -1;    ///< index of the innermost open `{` around it, -1 if none
  std::uint32_t span = 0;     ///< statement span: at most one diagnostic per span
  bool hidden = false;        ///< comment, newline inside brackets, or a reported bad token
};

/// A top-level statement as cut out by the pre-scan: tokens [first, term), ended by `term`.
struct Chunk {
  std::uint32_t first = 0, term = 0;
  bool forced = false;           ///< ended at a top-level keyword inside an unclosed `{`
  bool rejected = false;         ///< too deep or too long: reported and not parsed
  std::uint32_t eof_span = 0;    ///< span of errors found at the statement's end
  std::int32_t open_brace = -1;  ///< innermost `{` still open at the end, -1 if none
};

/// What a diagnostic says, where the cascade filter needs to know.
enum class DiagKind : std::uint8_t {
  plain,
  dangling,  ///< an expression missing at the end of a line ("expected an expression after '+'")
};

struct PendingDiag {
  SourceRange range;
  std::string message;
  std::uint32_t span = 0;
  DiagKind kind = DiagKind::plain;
};

struct ParseState {
  std::uint32_t file = 0;
  std::string_view text;
  ParseOptions opts;
  std::vector<Tok> toks;  ///< ends with one tok_eof
  std::vector<Chunk> chunks;
  std::vector<PendingDiag> diags;

  std::string_view text_of(const Tok& t) const { return text.substr(t.start, t.stop - t.start); }
  SourceRange range(const Tok& t) const { return {file, t.line, t.col, t.end_line, t.end_col}; }
  SourceRange range(std::size_t first, std::size_t last) const {
    return {file, toks[first].line, toks[first].col, toks[last].end_line, toks[last].end_col};
  }
  /// One column just after `t` (where something missing after it would go).
  SourceRange after(const Tok& t) const {
    return {file, t.end_line, t.end_col, t.end_line, t.end_col + 1};
  }
  void error(std::uint32_t span, SourceRange r, std::string message,
             DiagKind kind = DiagKind::plain) {
    diags.push_back({r, std::move(message), span, kind});
  }
  void error_at(std::size_t tok, std::string message) {
    error(toks[tok].span, range(toks[tok]), std::move(message));
  }
};

/// Lexes `state.text` into `state.toks` (never fails: bad input becomes error tokens).
void lex(ParseState& state);
/// The same with the generated NtlLexer (slow; the reference lex() is tested against).
void lex_reference(ParseState& state);

/// Sets t.end_line/end_col from its text (a newline token is one column wide).
inline void end_position(std::string_view text, Tok& t, int nl_type) {
  t.end_line = t.line;
  t.end_col = t.col;
  for (std::uint32_t k = t.start; k < t.stop; ++k) {
    if (text[k] == '\n' && k + 1 < t.stop) {
      ++t.end_line;
      t.end_col = 1;
    } else {
      ++t.end_col;
    }
  }
  if (t.type == nl_type) t.end_col = t.col + 1;
}
/// Reports bad tokens, unbalanced brackets, too deep or too long statements; hides newlines
/// inside brackets; fills Tok::bracket/brace/span and cuts the file into `state.chunks`.
void prescan(ParseState& state);
/// Parses every chunk that was not rejected and appends its item to `module`.
void parse_chunks(ParseState& state, ast::Module& module);

/// `'text'` (built without operator+, which trips a GCC 12 -Wrestrict false positive).
inline std::string quote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

/// True for the keywords that begin a statement or a pair-body line.
bool starts_statement(int type);

/// A token as shown in a message: `'foo'`, `end of line`, `end of file`.
std::string describe(const ParseState& state, std::size_t tok);

}  // namespace naut::parse_detail
