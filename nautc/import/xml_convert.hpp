#pragma once
/// Translation of one original expression (OExpr) into a .ntl expression (ast::Expr), with the
/// shape bookkeeping the translation needs (`transpose(a)*b` → `dot(a, b)`, `elem(r,0,0)` →
/// `r.x`, comparisons → booleans, `fsum` → `sum`, `sph.L0` → `sph.L0` of lib/sph.ntl, …).
///
/// Needs: the workspace symbols declared so far (ConvertContext::symbols, visible up to
/// `visible`), the case's dimension, an EvalEnv for the constant arguments (elem indices, kernel
/// indices, identity size).
/// Guarantees: a translated expression whose every node has the range of the XML text it came
/// from, or an error in `diags` (unknown name or function, wrong argument count, a function with
/// no .ntl equivalent, a shape the original would reject) and nullopt. Uses of functions whose
/// original behaviour differs (a bug the import fixes, say) add one report entry each.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ast/ast.hpp"
#include "import/import.hpp"
#include "import/xml_eval.hpp"
#include "import/xml_expr.hpp"

namespace naut::xml {

/// The shape of a value in the original's terms (a transposed vector is a `row`).
enum class OShape : std::uint8_t { unknown, scalar, vector, matrix, row };

enum class SymKind : std::uint8_t { constant, variable, field };

struct Symbol {
  std::string xml_name;  ///< as the XML spells it
  std::string name;      ///< the .ntl identifier
  SymKind kind = SymKind::constant;
  OShape shape = OShape::unknown;
  int order = 0;  ///< declaration order (constants, variables, fields)
  std::uint32_t line = 0;
};

struct ConvertContext {
  int dim = 0;
  Diagnostics* diags = nullptr;
  ImportReport* report = nullptr;
  const std::vector<Symbol>* symbols = nullptr;
  int visible = 1 << 30;  ///< symbols with order >= visible are not declared yet
  bool particles = true;  ///< r, id, gid and fields are available
  std::string section;    ///< for messages: "<constants>", …
  EvalEnv env;
  std::vector<std::string> modules;   ///< lib/ modules used, in order of first use
  std::set<std::string> notes_given;  ///< report notes already given (once each)

  const Symbol* find(const std::string& xml_name) const;
  void note_once(const std::string& key, std::uint32_t line, const std::string& text);
};

struct Converted {
  ast::ExprPtr expr;  ///< null for a row (see row_of)
  OShape shape = OShape::unknown;
  bool boolean = false;
  ast::ExprPtr row_of;   ///< row: the column vector whose transpose this is
  bool row_neg = false;  ///< row: negated
};

std::optional<Converted> convert(const OExpr& e, ConvertContext& ctx);

/// A numeric value (a boolean becomes `if(c, 1, 0)`); a row vector is an error.
ast::ExprPtr as_value(Converted c, ConvertContext& ctx, const SourceRange& range);
/// A boolean (a number `x` becomes `x != 0`, a literal `1` becomes `true`).
ast::ExprPtr as_condition(Converted c);

/// Shape conversion for declarations.
std::optional<Shape> ntl_shape(OShape s);

// AST building helpers.
ast::ExprPtr make_number(double v, std::string spelling, const SourceRange& r);
ast::ExprPtr make_name(std::string name, const SourceRange& r);

}  // namespace naut::xml
