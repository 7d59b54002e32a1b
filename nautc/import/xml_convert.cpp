#include "import/xml_convert.hpp"

#include <algorithm>
#include <cmath>

#include "import/xml_convert_impl.hpp"
#include "import/xml_table.hpp"

namespace naut::xml {

using ast::BinaryOp;
using ast::ExprPtr;
using ast::UnaryOp;

const Symbol* ConvertContext::find(const std::string& xml_name) const {
  std::string dotless = xml_name;
  std::replace(dotless.begin(), dotless.end(), '.', '_');
  for (const std::string& n : {xml_name, dotless})
    for (const Symbol& s : *symbols)
      if (s.xml_name == n) return &s;
  return nullptr;
}

void ConvertContext::note_once(const std::string& key, std::uint32_t line,
                               const std::string& text) {
  if (!notes_given.insert(key).second) return;
  report->entries.push_back({line, text});
}

ExprPtr make_number(double v, std::string spelling, const SourceRange& r) {
  return ast::make_expr(ast::NumberLit{v, std::move(spelling)}, r);
}
ExprPtr make_name(std::string name, const SourceRange& r) {
  return ast::make_expr(ast::NameRef{std::move(name)}, r);
}

std::optional<Shape> ntl_shape(OShape s) {
  switch (s) {
    case OShape::scalar:
      return Shape::scalar;
    case OShape::vector:
      return Shape::vector;
    case OShape::matrix:
      return Shape::matrix;
    default:
      return std::nullopt;
  }
}

namespace detail {

// ------------------------------------------------------------------ names

std::optional<Converted> Converter::name(const OExpr& e) {
  if (const Symbol* s = ctx_.find(e.text)) {
    if (s->order >= ctx_.visible)
      return error(e.range, "`" + e.text +
                                "` is used before it is declared (the original reads "
                                "<constants>, <variables>, <particle_system>, "
                                "<fields> in this order)");
    if (s->kind == SymKind::field && !ctx_.particles)
      return error(e.range, "the field `" + e.text + "` is not available in " + ctx_.section);
    return value(make_name(s->name, e.range), s->shape);
  }
  std::string n = e.text;
  std::replace(n.begin(), n.end(), '.', '_');
  return builtin_name(e, n);
}

std::optional<Converted> Converter::builtin_name(const OExpr& e, const std::string& n) {
  const SourceRange& r = e.range;
  if (n == "r" || n == "id" || n == "gid") {
    if (!ctx_.particles) return error(r, "`" + n + "` is not available in " + ctx_.section);
    return value(make_name(n, r), n == "r" ? OShape::vector : OShape::scalar);
  }
  if (n == "dt" || n == "pi") return value(make_name(n, r), OShape::scalar);
  if (n == "true" || n == "false") return value(make_bool(n == "true", r), OShape::scalar, true);
  if (n == "e_i" || n == "e_j" || n == "e_k") {
    int axis = n[2] - 'i';
    if (axis >= ctx_.dim)
      return error(r, "`" + e.text + "` needs " + std::to_string(axis + 1) +
                          " dimensions, but the case has " + std::to_string(ctx_.dim));
    return value(make_name(std::string("e_") + static_cast<char>('x' + axis), r), OShape::vector);
  }
  if (is_kernel_name(n)) {
    if (n.starts_with("We"))
      ctx_.note_once("gaussian", r.line,
                     "the original's (X) Gaussian kernels (`" + n +
                         "`) were not normalised; .ntl's are (values differ by a constant factor)");
    return value(make_name(n, r), OShape::scalar);
  }
  const std::pair<const char*, int> numeric[] = {
      {"ASCII", 0}, {"BINARY", 1}, {"periodic", 0}, {"symmetric", 1}, {"cutoff", 2}};
  for (auto [word, v] : numeric)
    if (n == word) return value(make_number(v, std::to_string(v), r), OShape::scalar);
  return error(r, "unknown name `" + e.text + "`");
}

// ------------------------------------------------------------------ operators

std::optional<Converted> Converter::negate(const OExpr& e) {
  auto c = operand(e.args[0]);
  if (!c) return std::nullopt;
  if (c->shape == OShape::row) {
    c->row_neg = !c->row_neg;
    return c;
  }
  return value(make_unary(UnaryOp::neg, std::move(c->expr), e.range), c->shape);
}

std::optional<Converted> Converter::binary(const OExpr& e) {
  auto a = operand(e.args[0]);
  auto b = operand(e.args[1]);
  if (!a || !b) return std::nullopt;
  switch (e.op) {
    case '+':
    case '-':
      return add(e, std::move(*a), std::move(*b));
    case '*':
      return multiply(e, std::move(*a), std::move(*b));
    case '/':
      return divide(e, std::move(*a), std::move(*b));
    case ':':
    case '%':
      return elementwise(e, std::move(*a), std::move(*b));
    default:
      return power(e, std::move(*a), std::move(*b));
  }
}

std::optional<Converted> Converter::add(const OExpr& e, Converted a, Converted b) {
  BinaryOp op = e.op == '+' ? BinaryOp::add : BinaryOp::sub;
  if (a.shape == OShape::row && b.shape == OShape::row) {
    auto sum = make_binary(op, row_vector(a, e.range), row_vector(b, e.range), e.range);
    return row(std::move(sum), false);
  }
  if (a.shape != OShape::unknown && b.shape != OShape::unknown && a.shape != b.shape)
    return error(e.range, std::string("`") + e.op + "` needs operands of the same shape, not " +
                              shape_word(a.shape) + " and " + shape_word(b.shape));
  OShape s = a.shape != OShape::unknown ? a.shape : b.shape;
  return value(make_binary(op, std::move(a.expr), std::move(b.expr), e.range), s);
}

std::optional<Converted> Converter::multiply(const OExpr& e, Converted a, Converted b) {
  const SourceRange& r = e.range;
  OShape sa = a.shape, sb = b.shape;
  if (sa == OShape::row && sb == OShape::vector) {  // transpose(u)*v: a dot product
    bool neg = a.row_neg;
    a.row_neg = false;
    auto d = make_call("dot", r, list(row_vector(a, r), std::move(b.expr)), r);
    return value(neg ? make_unary(UnaryOp::neg, std::move(d), r) : std::move(d), OShape::scalar);
  }
  if (sa == OShape::vector && sb == OShape::row)
    return value(make_call("outer", r, list(std::move(a.expr), row_vector(b, r)), r),
                 OShape::matrix);
  if (sa == OShape::row && (sb == OShape::scalar || sb == OShape::matrix)) {
    ExprPtr u = row_vector(a, r);
    ExprPtr m = sb == OShape::matrix ? make_call("transpose", r, list(std::move(b.expr)), r)
                                     : std::move(b.expr);
    return row(make_binary(BinaryOp::mul, std::move(m), std::move(u), r), false);
  }
  if (sb == OShape::row && sa == OShape::scalar)
    return row(make_binary(BinaryOp::mul, std::move(a.expr), row_vector(b, r), r), false);
  if (sa == OShape::row || sb == OShape::row)
    return error(r, std::string("`*` of ") + shape_word(sa) + " and " + shape_word(sb) +
                        " has no .ntl equivalent");
  if ((sa == OShape::vector && sb == OShape::vector) ||
      (sa == OShape::vector && sb == OShape::matrix))
    return error(r, std::string("`*` is a matrix product: ") + shape_word(sa) + " times " +
                        shape_word(sb) +
                        " does not fit (use `:` for the element-wise product, "
                        "or transpose(a)*b for the dot product)");
  OShape s = OShape::unknown;
  if (sa == OShape::scalar)
    s = sb;
  else if (sb == OShape::scalar)
    s = sa;
  else if (sa == OShape::matrix && sb != OShape::unknown)
    s = sb;
  return value(make_binary(BinaryOp::mul, std::move(a.expr), std::move(b.expr), r), s);
}

std::optional<Converted> Converter::divide(const OExpr& e, Converted a, Converted b) {
  if (b.shape != OShape::scalar && b.shape != OShape::unknown)
    return error(e.args[1].range,
                 std::string("`/` needs a scalar divisor, not ") + shape_word(b.shape));
  if (a.shape == OShape::row)
    return row(make_binary(BinaryOp::div, row_vector(a, e.range), std::move(b.expr), e.range),
               false);
  return value(make_binary(BinaryOp::div, std::move(a.expr), std::move(b.expr), e.range), a.shape);
}

std::optional<Converted> Converter::elementwise(const OExpr& e, Converted a, Converted b) {
  const SourceRange& r = e.range;
  bool mul = e.op == ':';
  if (!mul)
    ctx_.note_once("%", r.line,
                   "`%` (element-wise division) had no precedence in the original and broke "
                   "inside brackets; imported with the precedence of `/`, as `ediv` (or `/` by a "
                   "scalar)");
  if (a.shape == OShape::row || b.shape == OShape::row)
    return error(r, std::string("`") + e.op + "` of a transposed vector has no .ntl equivalent");
  if (b.shape == OShape::scalar || (mul && a.shape == OShape::scalar)) {
    OShape s = b.shape == OShape::scalar ? a.shape : b.shape;
    return value(
        make_binary(mul ? BinaryOp::mul : BinaryOp::div, std::move(a.expr), std::move(b.expr), r),
        s);
  }
  if (a.shape != OShape::unknown && b.shape != OShape::unknown && a.shape != b.shape)
    return error(r, std::string("`") + e.op + "` needs operands of the same shape, not " +
                        shape_word(a.shape) + " and " + shape_word(b.shape));
  OShape s = a.shape != OShape::unknown ? a.shape : b.shape;
  return value(make_call(mul ? "emul" : "ediv", r, list(std::move(a.expr), std::move(b.expr)), r),
               s);
}

std::optional<Converted> Converter::power(const OExpr& e, Converted a, Converted b) {
  const SourceRange& r = e.range;
  if (b.shape != OShape::scalar && b.shape != OShape::unknown)
    return error(e.args[1].range, "the exponent of `^` must be a scalar");
  if (a.shape == OShape::scalar || a.shape == OShape::unknown)
    return value(make_binary(BinaryOp::pow, std::move(a.expr), std::move(b.expr), r), a.shape);
  if (a.shape != OShape::matrix)
    return error(r, std::string("`^` of ") + shape_word(a.shape) + " has no .ntl equivalent");
  auto n = constant_int(e.args[1], "the exponent of a matrix power");
  if (!n) return std::nullopt;
  if (*n < 0 || *n > 3)
    return error(e.args[1].range, "a matrix power is translated only for exponents 0 to 3");
  if (*n == 0) return value(make_call("identity", r, {}, r), OShape::matrix);
  ExprPtr out = std::move(a.expr);
  for (int k = 1; k < *n; ++k) {  // A*A*…, the base translated again for each factor
    auto again = plain(e.args[0]);
    if (!again) return std::nullopt;
    out = make_binary(BinaryOp::mul, std::move(out), std::move(again), r);
  }
  return value(std::move(out), OShape::matrix);
}

std::optional<Converted> Converter::tensor(const OExpr& e) {
  const int d = ctx_.dim;
  if (e.rows == 1)
    return error(e.range,
                 "a row vector (`a;b;c`) has no .ntl equivalent: write the column "
                 "vector `a|b|c`");
  bool is_vector = e.cols == 1 && e.rows == d;
  bool is_matrix = e.rows == d && e.cols == d;
  if (!is_vector && !is_matrix)
    return error(e.range, "a " + std::to_string(e.rows) + "×" + std::to_string(e.cols) +
                              " tensor does not fit a " + std::to_string(d) +
                              "-dimensional case (vectors have " + std::to_string(d) +
                              " components, matrices " + std::to_string(d) + "×" +
                              std::to_string(d) + ")");
  std::vector<ExprPtr> rows;
  for (int i = 0; i < e.rows; ++i) {
    std::vector<ExprPtr> cols;
    for (int j = 0; j < e.cols; ++j) {
      const OExpr& c = e.args[static_cast<std::size_t>(i * e.cols + j)];
      OShape s = OShape::unknown;
      ExprPtr x = plain(c, &s);
      if (!x) return std::nullopt;
      if (s != OShape::scalar && s != OShape::unknown)
        return error(c.range,
                     std::string("a tensor component must be a scalar, not ") + shape_word(s));
      cols.push_back(std::move(x));
    }
    if (is_vector)
      rows.push_back(std::move(cols.front()));
    else
      rows.push_back(ast::make_expr(ast::VectorLit{std::move(cols)}, e.range));
  }
  return value(ast::make_expr(ast::VectorLit{std::move(rows)}, e.range),
               is_vector ? OShape::vector : OShape::matrix);
}

std::optional<int> Converter::constant_int(const OExpr& e, const std::string& what) {
  EvalResult v = evaluate(e, ctx_.env);
  if (!v.value || !v.value->is_scalar()) {
    error(e.range, what + " must be a constant number" + (v.value ? "" : ": " + v.error));
    return std::nullopt;
  }
  double x = v.value->v[0];
  if (x != std::floor(x)) {
    error(e.range, what + " must be a whole number");
    return std::nullopt;
  }
  // Outside int's range the cast is undefined behaviour (found by fuzz_xml).
  if (!(x >= -2147483648.0 && x <= 2147483647.0)) {
    error(e.range, what + " is out of range");
    return std::nullopt;
  }
  return static_cast<int>(x);
}

}  // namespace detail

using namespace detail;

std::optional<Converted> convert(const OExpr& e, ConvertContext& ctx) {
  Converter c(ctx);
  return c.run(e);
}

ExprPtr as_value(Converted c, ConvertContext& ctx, const SourceRange& range) {
  if (c.shape == OShape::row) {
    ctx.diags->error(range,
                     "a transposed vector has no .ntl equivalent here (only "
                     "transpose(a)*b, a*transpose(b) and transpose(transpose(a)) do)");
    return nullptr;
  }
  if (!c.boolean) return std::move(c.expr);
  if (auto* b = std::get_if<ast::BoolLit>(&c.expr->node))
    return make_number(b->value ? 1 : 0, b->value ? "1" : "0", c.expr->range);
  SourceRange r = c.expr->range;
  return make_call("if", r, list(std::move(c.expr), make_number(1, "1", r), make_number(0, "0", r)),
                   r);
}

ExprPtr as_condition(Converted c) {
  if (c.boolean) return std::move(c.expr);
  SourceRange r = c.expr->range;
  if (auto* n = std::get_if<ast::NumberLit>(&c.expr->node)) return make_bool(n->value != 0, r);
  return make_binary(BinaryOp::ne, std::move(c.expr), make_number(0, "0", r), r);
}

}  // namespace naut::xml
