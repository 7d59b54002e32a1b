#pragma once
/// Parse stage: `.ntl` text → ast::Module. The only stage that includes ANTLR headers.
///
/// Needs: the file's text registered in the SourceManager behind `diags`.
/// Guarantees: every syntax error is reported to `diags` (1-based columns, messages in the
/// user's words, one per mistake) and parsing goes on after it; the returned Module holds every
/// item that parsed; all nodes carry valid source ranges. Never throws, never overflows the
/// stack: input nested deeper than `max_depth` levels is rejected with a diagnostic.
#include <cstdint>

#include "ast/ast.hpp"
#include "diag/diagnostics.hpp"

namespace naut {

struct ParseOptions {
  int max_depth = 256;       ///< deepest expression nesting accepted
  int max_operators = 4000;  ///< most operators in one statement (bounds the AST's depth)
};

ast::Module parse_module(std::uint32_t file, Diagnostics& diags, const ParseOptions& opts = {});

}  // namespace naut
