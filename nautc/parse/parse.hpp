#pragma once
/// Parse stage: `.ntl` text → ast::Module. The only stage that includes ANTLR headers.
///
/// Needs: the file's text registered in the SourceManager behind `diags`.
/// Guarantees: every syntax error is reported to `diags` (1-based columns, messages in the
/// user's words, one per mistake) and parsing goes on after it; the returned Module holds every
/// item that parsed (an item with a syntax error is left out); all nodes carry valid source
/// ranges (1-based, bytes; a parenthesized expression's range covers its parentheses); numbers
/// keep their spelling; full-line `//` comments before an item or equation are attached to it
/// (without `//` and one following space). Never throws, never overflows the stack: a statement
/// nested deeper than `max_depth` levels (brackets, braces, prefix and right-associative
/// operators) or with more than `max_operators` operators is rejected with a diagnostic, so no
/// expression in the AST is deeper than max_depth + max_operators. Module::name is the file stem.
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
