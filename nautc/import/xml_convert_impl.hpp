#pragma once
/// Internal to the XML importer: the Converter behind xml::convert (xml_convert.cpp holds names,
/// operators and tensors; xml_convert_calls.cpp the function calls) and small AST builders.
#include "import/xml_convert.hpp"
#include "import/xml_table.hpp"

namespace naut::xml::detail {

using ast::BinaryOp;
using ast::ExprPtr;
using ast::UnaryOp;

inline ExprPtr make_bool(bool v, const SourceRange& r) {
  return ast::make_expr(ast::BoolLit{v}, r);
}
inline ExprPtr make_unary(UnaryOp op, ExprPtr e, const SourceRange& r) {
  return ast::make_expr(ast::Unary{op, std::move(e)}, r);
}
inline ExprPtr make_binary(BinaryOp op, ExprPtr a, ExprPtr b, const SourceRange& r) {
  return ast::make_expr(ast::Binary{op, std::move(a), std::move(b)}, r);
}
inline ExprPtr make_call(std::string callee, const SourceRange& callee_range,
                         std::vector<ExprPtr> args, const SourceRange& r) {
  ast::Call c;
  c.callee = std::move(callee);
  c.callee_range = callee_range;
  c.args = std::move(args);
  return ast::make_expr(std::move(c), r);
}
inline ExprPtr make_member(ExprPtr base, int axis, const SourceRange& r) {
  ast::Member m;
  m.base = std::move(base);
  m.member = std::string(1, static_cast<char>('x' + axis));
  m.member_range = r;
  return ast::make_expr(std::move(m), r);
}
inline std::vector<ExprPtr> list(ExprPtr a, ExprPtr b = nullptr, ExprPtr c = nullptr) {
  std::vector<ExprPtr> out;
  for (ExprPtr* e : {&a, &b, &c})
    if (*e) out.push_back(std::move(*e));
  return out;
}

inline const char* shape_word(OShape s) {
  switch (s) {
    case OShape::scalar:
      return "a scalar";
    case OShape::vector:
      return "a vector";
    case OShape::matrix:
      return "a matrix";
    case OShape::row:
      return "a transposed vector";
    default:
      return "a value";
  }
}

inline Converted value(ExprPtr e, OShape s, bool boolean = false) {
  Converted c;
  c.expr = std::move(e);
  c.shape = s;
  c.boolean = boolean;
  return c;
}
inline Converted row(ExprPtr of, bool neg) {
  Converted c;
  c.shape = OShape::row;
  c.row_of = std::move(of);
  c.row_neg = neg;
  return c;
}
/// The column vector a row is the transpose of, with its sign.
inline ExprPtr row_vector(Converted& c, const SourceRange& r) {
  return c.row_neg ? make_unary(UnaryOp::neg, std::move(c.row_of), r) : std::move(c.row_of);
}

class Converter {
 public:
  explicit Converter(ConvertContext& ctx) : ctx_(ctx) {}

  std::optional<Converted> run(const OExpr& e) {
    switch (e.kind) {
      case OExpr::Kind::number:
        return value(make_number(e.number, e.text, e.range), OShape::scalar);
      case OExpr::Kind::name:
        return name(e);
      case OExpr::Kind::negate:
        return negate(e);
      case OExpr::Kind::binary:
        return binary(e);
      case OExpr::Kind::tensor:
        return tensor(e);
      case OExpr::Kind::call:
        return call(e);
    }
    return std::nullopt;
  }

 private:
  std::nullopt_t error(const SourceRange& r, std::string msg) {
    ctx_.diags->error(r, std::move(msg));
    return std::nullopt;
  }

  /// A numeric operand (booleans become 0/1); rows are kept as rows.
  std::optional<Converted> operand(const OExpr& e) {
    auto c = run(e);
    if (c && c->boolean) c = value(as_value(std::move(*c), ctx_, e.range), OShape::scalar);
    return c;
  }
  /// A numeric, non-row operand.
  ExprPtr plain(const OExpr& e, OShape* shape = nullptr) {
    auto c = run(e);
    if (!c) return nullptr;
    if (shape) *shape = c->shape;
    return as_value(std::move(*c), ctx_, e.range);
  }

  std::optional<Converted> name(const OExpr& e);
  std::optional<Converted> builtin_name(const OExpr& e, const std::string& n);
  std::optional<Converted> negate(const OExpr& e);
  std::optional<Converted> binary(const OExpr& e);
  std::optional<Converted> add(const OExpr& e, Converted a, Converted b);
  std::optional<Converted> multiply(const OExpr& e, Converted a, Converted b);
  std::optional<Converted> divide(const OExpr& e, Converted a, Converted b);
  std::optional<Converted> elementwise(const OExpr& e, Converted a, Converted b);
  std::optional<Converted> power(const OExpr& e, Converted a, Converted b);
  std::optional<Converted> tensor(const OExpr& e);
  std::optional<Converted> call(const OExpr& e);
  std::optional<Converted> same(const OExpr& e, const FnInfo& f);
  std::optional<Converted> special(const OExpr& e, const FnInfo& f);
  std::optional<Converted> if_call(const OExpr& e);
  std::optional<Converted> elem(const OExpr& e);
  std::optional<Converted> transpose(const OExpr& e);
  std::optional<Converted> logic(const OExpr& e, const FnInfo& f);
  std::optional<Converted> compare(const OExpr& e, const FnInfo& f);
  std::optional<Converted> reduction(const OExpr& e, const FnInfo& f);
  std::optional<Converted> interaction(const OExpr& e, const FnInfo& f);
  ExprPtr kernel_arg(const OExpr& e, const FnInfo& f);
  std::optional<int> constant_int(const OExpr& e, const std::string& what);

  ConvertContext& ctx_;
};

}  // namespace naut::xml::detail
