#pragma once
/// The original's expression syntax (pmExpression_parser / pmTensor_parser) → OExpr, a tree that
/// mirrors it before any translation to .ntl.
///
/// Needs: a ValueText, an attribute value with the XML byte offset of each of its characters.
/// Guarantees: `parse_value` returns a tree whose every node has a valid range into the XML file
/// and whose depth is at most 200 (so that recursive passes cannot overflow the stack), or
/// reports exactly one syntax error (`CASE.xml:LINE:COL: error: …`) and returns nullopt.
/// Precedence follows the original: `+ -` < `* / : %` < `^` (right-associative), unary minus;
/// identifiers may be dotted (`sph.L0`, `e.k`); `|` (rows) and `;` (columns) build a tensor only
/// at the top level of a value, and only where `allow_tensor` is set.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostics.hpp"

namespace naut::xml {

/// A decoded attribute value and, for each character, its byte offset in the XML file.
struct ValueText {
  std::string text;
  std::vector<std::uint32_t> offsets;  ///< text.size() + 1 entries; the last is one past the end
  std::uint32_t file = 0;
  const SourceFile* source = nullptr;

  /// The XML range of the characters [begin, end) of `text`.
  SourceRange range(std::size_t begin, std::size_t end) const;
  SourceRange whole() const { return range(0, text.size()); }
  /// The characters [begin, end) with their offsets.
  ValueText sub(std::size_t begin, std::size_t end) const;
};

/// The range of the bytes [begin, end) of an XML file (1-based line and column).
SourceRange offset_range(const SourceFile& source, std::uint32_t file, std::size_t begin,
                         std::size_t end);

struct OExpr {
  enum class Kind : std::uint8_t { number, name, call, binary, negate, tensor };
  Kind kind = Kind::number;
  double number = 0;
  std::string text;  ///< number: spelling (.ntl-compatible); name / call: the name as written
  char op = 0;       ///< binary: one of + - * / : % ^
  std::vector<OExpr> args;  ///< call arguments; binary lhs, rhs; negate operand; tensor row-major
  int rows = 0, cols = 0;   ///< tensor only
  SourceRange range;        ///< the whole expression
  SourceRange name_range;   ///< call: the function name
  std::string source;       ///< the expression's text as written
  int depth = 1;            ///< nesting depth of the tree (the parser rejects deep input)
};

std::optional<OExpr> parse_value(const ValueText& value, Diagnostics& diags, bool allow_tensor);

/// `sph.L0` → `sph_l0`: the key under which the original matches a function name
/// (case-insensitively, dots and underscores alike).
std::string function_key(const std::string& name);

}  // namespace naut::xml
