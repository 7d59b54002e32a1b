// parse_module(): lex → pre-scan → parse each statement → AST, on a reused thread with a large
// stack.
#include "parse/parse.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <unordered_set>

#include "diag/big_stack.hpp"
#include "parse/state.hpp"

namespace naut {
namespace {

using parse_detail::DiagKind;
using parse_detail::ParseState;
using parse_detail::PendingDiag;

constexpr std::size_t max_file_size = std::size_t{1} << 30;

void parse_all(ParseState& state, ast::Module& module) {
  try {
    parse_detail::lex(state);
    parse_detail::prescan(state);
    parse_detail::parse_chunks(state, module);
  } catch (const std::bad_alloc&) {
    state.error(~0u, {}, "out of memory while parsing");
  } catch (const std::exception& e) {
    state.error(~0u, {}, std::string("internal compiler error while parsing: ") + e.what());
  } catch (...) {
    state.error(~0u, {}, "internal compiler error while parsing");
  }
}

// True if line `line` starts with a token that could continue an expression (a name, a
// number, a bracket, an operator), not with a keyword that starts a statement of its own.
bool continuation_line(const ParseState& s, std::uint32_t line) {
  auto it =
      std::lower_bound(s.toks.begin(), s.toks.end(), line,
                       [](const parse_detail::Tok& t, std::uint32_t l) { return t.line < l; });
  while (it != s.toks.end() && it->line == line && it->hidden) ++it;
  if (it == s.toks.end() || it->line != line) return false;
  return !parse_detail::starts_statement(it->type);
}

// One diagnostic per statement span (the first reported wins), in source order, without the
// cascade of a line that only continues a dangling one ("x = a +" then "b" on the next line).
void emit(const ParseState& s, std::vector<PendingDiag>& pending, Diagnostics& diags) {
  std::vector<PendingDiag> kept;
  std::unordered_set<std::uint32_t> seen;
  for (auto& d : pending)
    if (d.span == ~0u || seen.insert(d.span).second) kept.push_back(std::move(d));
  std::stable_sort(kept.begin(), kept.end(), [](const PendingDiag& a, const PendingDiag& b) {
    return a.range.line != b.range.line ? a.range.line < b.range.line : a.range.col < b.range.col;
  });
  std::uint32_t dangling_line = 0;  // the line after a dangling diagnostic
  for (auto& d : kept) {
    bool continues = d.range.line == dangling_line && continuation_line(s, d.range.line);
    if (!continues) diags.error(d.range, d.message);
    dangling_line = d.kind == DiagKind::dangling ? d.range.line + 1 : 0;
  }
}

// --- comment side channel (owned by the printer's engineer): every comment token, in order.
bool is_comment(const parse_detail::Tok& t, std::string_view text) {
  return t.hidden && text.size() >= 2 && text[0] == '/' && (text[1] == '/' || text[1] == '*');
}
void collect_comments(const ParseState& s, ast::Module& module) {
  for (std::size_t k = 0; k < s.toks.size(); ++k) {
    const parse_detail::Tok& t = s.toks[k];
    if (!is_comment(t, s.text_of(t))) continue;
    // Trailing: code ends on the comment's first line, or a trailing comment ends there.
    bool trailing = false;
    for (std::size_t j = k; j-- > 0 && s.toks[j].end_line == t.line;) {
      const bool comment = is_comment(s.toks[j], s.text_of(s.toks[j]));
      trailing = comment ? module.comments.back().trailing
                         : s.text_of(s.toks[j]).find('\n') == std::string_view::npos;
      break;
    }
    module.comments.push_back({std::string(s.text_of(t)), s.range(t), trailing});
  }
}

}  // namespace

ast::Module parse_module(std::uint32_t file, Diagnostics& diags, const ParseOptions& opts) {
  ast::Module module;
  module.file = file;
  const SourceManager& sources = diags.sources();
  if (file == 0 || file > sources.size()) {
    diags.error({}, "internal compiler error: parse_module called with an unknown file");
    return module;
  }
  const SourceFile& source = sources.file(file);
  module.name = std::filesystem::path(source.path).stem().string();
  if (source.text.size() >= max_file_size) {
    diags.error_at_file(source.path, "file too large to parse (1 GB or more)");
    return module;
  }
  ParseState state;
  state.file = file;
  state.text = source.text;
  state.opts = opts;
  state.opts.max_depth = std::clamp(state.opts.max_depth, 1, 10000);
  state.opts.max_operators = std::clamp(state.opts.max_operators, 1, 100000);
  with_big_stack([&] { parse_all(state, module); });  // diag/big_stack.hpp
  collect_comments(state, module);
  emit(state, state.diags, diags);
  return module;
}

}  // namespace naut
