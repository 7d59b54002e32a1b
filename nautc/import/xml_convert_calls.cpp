// Function calls of the original's catalogue → .ntl (the Converter's second half).
#include <algorithm>
#include <cmath>

#include "import/xml_convert_impl.hpp"

namespace naut::xml::detail {

namespace {

std::string arguments(int n) {
  return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

bool uses_rand(const OExpr& e) {
  if (e.kind == OExpr::Kind::call && function_key(e.text) == "rand") return true;
  return std::any_of(e.args.begin(), e.args.end(), uses_rand);
}

/// The result shape of an interaction from its rule and its arguments' shapes.
OShape interaction_shape(const FnInfo& f, const std::vector<OShape>& args, int dim) {
  OShape a = f.shape_arg < static_cast<int>(args.size()) ? args[f.shape_arg] : OShape::unknown;
  switch (f.result) {
    case ResultRule::like_arg:
      return a;
    case ResultRule::gradient:
      return a == OShape::scalar   ? OShape::vector
             : a == OShape::vector ? OShape::matrix
                                   : OShape::unknown;
    case ResultRule::divergence:
      return a == OShape::vector   ? OShape::scalar
             : a == OShape::matrix ? OShape::vector
                                   : OShape::unknown;
    case ResultRule::square:
      return a == OShape::scalar   ? OShape::scalar
             : a == OShape::vector ? OShape::matrix
                                   : OShape::unknown;
    case ResultRule::vector:
      return OShape::vector;
    case ResultRule::matrix:
      return OShape::matrix;
    case ResultRule::scalar:
      return OShape::scalar;
    case ResultRule::torque:
      return dim == 3 ? OShape::vector : OShape::scalar;
    default:
      return OShape::unknown;
  }
}

}  // namespace

std::optional<Converted> Converter::call(const OExpr& e) {
  std::string key = function_key(e.text);
  const FnInfo* f = find_function(key);
  if (!f) return error(e.name_range, "unknown function `" + e.text + "`");
  if (f->kind == FnKind::none)
    return error(e.name_range, "`" + e.text + "` " + std::string(f->note));
  int n = static_cast<int>(e.args.size());
  if (n < f->min_args || n > f->max_args) {
    std::string what = key == "if" ? " (condition, then, else)" : "";
    return error(e.range, "`" + e.text + "` takes " + arguments(f->min_args) + what + ", but " +
                              std::to_string(n) + (n == 1 ? " is" : " are") + " given");
  }
  if (!f->note.empty() && f->kind != FnKind::interaction)
    ctx_.note_once(std::string(f->note), e.range.line, std::string(f->note));
  switch (f->kind) {
    case FnKind::same:
      return same(e, *f);
    case FnKind::special:
      return special(e, *f);
    case FnKind::compare:
      return compare(e, *f);
    case FnKind::logic:
      return logic(e, *f);
    case FnKind::reduction:
      return reduction(e, *f);
    case FnKind::interaction:
      return interaction(e, *f);
    default:
      break;
  }
  // integrators: euler(x, x_dot, dt), …: the shape of x
  std::vector<ExprPtr> args;
  OShape s = OShape::unknown;
  for (std::size_t k = 0; k < e.args.size(); ++k) {
    OShape sk = OShape::unknown;
    args.push_back(plain(e.args[k], &sk));
    if (!args.back()) return std::nullopt;
    if (k == 0) s = sk;
  }
  return value(make_call(std::string(f->target), e.name_range, std::move(args), e.range), s);
}

std::optional<Converted> Converter::same(const OExpr& e, const FnInfo& f) {
  std::vector<ExprPtr> args;
  std::vector<OShape> shapes;
  for (const OExpr& a : e.args) {
    OShape s = OShape::unknown;
    args.push_back(plain(a, &s));
    if (!args.back()) return std::nullopt;
    shapes.push_back(s);
  }
  std::string_view t = f.target;
  const SourceRange& r = e.range;
  OShape s = shapes.empty() ? OShape::scalar : shapes[0];
  if (shapes.size() == 2 && s == OShape::scalar) s = shapes[1];
  if (t == "cross") {
    if (ctx_.dim != 3) return error(r, "`cross` needs a 3-dimensional case");
    s = OShape::vector;
  } else if (t == "rand") {
    s = OShape::scalar;
  } else if ((t == "trace" || t == "det" || t == "inverse") && shapes[0] == OShape::scalar) {
    if (t != "inverse") return value(std::move(args[0]), OShape::scalar);  // of a 1×1 tensor
    return value(make_binary(BinaryOp::div, make_number(1, "1", r), std::move(args[0]), r),
                 OShape::scalar);
  } else if (t == "trace" || t == "det") {
    if (shapes[0] == OShape::vector) return error(r, "`" + e.text + "` needs a matrix");
    s = OShape::scalar;
  }
  return value(make_call(std::string(t), e.name_range, std::move(args), r), s);
}

std::optional<Converted> Converter::special(const OExpr& e, const FnInfo& f) {
  std::string_view t = f.target;
  const SourceRange& r = e.range;
  if (t == "if") return if_call(e);
  if (t == "elem") return elem(e);
  if (t == "transpose") return transpose(e);
  if (t == "identity") {
    auto n = constant_int(e.args[0], "the size of `identity`");
    if (!n) return std::nullopt;
    if (*n != ctx_.dim)
      return error(e.args[0].range, "identity(" + std::to_string(*n) + ") does not fit a " +
                                        std::to_string(ctx_.dim) + "-dimensional case");
    return value(make_call("identity", e.name_range, {}, r), OShape::matrix);
  }
  OShape s = OShape::unknown;
  ExprPtr x = plain(e.args[0], &s);
  if (!x) return std::nullopt;
  if (t == "norm") {
    if (s == OShape::matrix) return error(r, "`magnitude` of a matrix has no .ntl equivalent");
    return value(
        make_call(s == OShape::scalar ? "abs" : "norm", e.name_range, list(std::move(x)), r),
        OShape::scalar);
  }
  if (s != OShape::scalar && s != OShape::unknown)
    return error(r, "`" + e.text + "` of " + shape_word(s) + " has no .ntl equivalent");
  ExprPtr one = make_number(1, "1", r);
  if (t == "cot" || t == "coth") {
    auto inner = make_call(t == "cot" ? "tan" : "tanh", e.name_range, list(std::move(x)), r);
    return value(make_binary(BinaryOp::div, std::move(one), std::move(inner), r), OShape::scalar);
  }
  if (t == "acot") {
    auto inv = make_binary(BinaryOp::div, std::move(one), std::move(x), r);
    return value(make_call("atan", e.name_range, list(std::move(inv)), r), OShape::scalar);
  }
  // trunc(x) = sign(x) * floor(abs(x)): x appears twice, so it must not draw random numbers
  if (uses_rand(e.args[0]))
    return error(r, "`trunc` of an expression that calls rand() cannot be translated");
  ExprPtr again = plain(e.args[0]);
  auto sign = make_call("sign", e.name_range, list(std::move(x)), r);
  auto fl = make_call("floor", e.name_range,
                      list(make_call("abs", e.name_range, list(std::move(again)), r)), r);
  return value(make_binary(BinaryOp::mul, std::move(sign), std::move(fl), r), OShape::scalar);
}

std::optional<Converted> Converter::if_call(const OExpr& e) {
  auto c = run(e.args[0]);
  if (!c) return std::nullopt;
  if (c->shape != OShape::scalar && c->shape != OShape::unknown)
    return error(e.args[0].range, std::string("the condition of `if` must be a scalar, not ") +
                                      shape_word(c->shape));
  OShape sa = OShape::unknown, sb = OShape::unknown;
  ExprPtr a = plain(e.args[1], &sa);
  ExprPtr b = plain(e.args[2], &sb);
  if (!a || !b) return std::nullopt;
  if (sa != OShape::unknown && sb != OShape::unknown && sa != sb)
    return error(e.range, std::string("the branches of `if` have different shapes: ") +
                              shape_word(sa) + " and " + shape_word(sb));
  OShape s = sa != OShape::unknown ? sa : sb;
  return value(make_call("if", e.name_range,
                         list(as_condition(std::move(*c)), std::move(a), std::move(b)), e.range),
               s);
}

std::optional<Converted> Converter::elem(const OExpr& e) {
  auto base = operand(e.args[0]);
  auto i = constant_int(e.args[1], "the row index of `elem`");
  auto j = constant_int(e.args[2], "the column index of `elem`");
  if (!base || !i || !j) return std::nullopt;
  const SourceRange& r = e.range;
  int row = *i, col = *j;
  auto out_of_range = [&] {
    return error(r, "elem(" + std::string(shape_word(base->shape)).substr(2) + ", " +
                        std::to_string(row) + ", " + std::to_string(col) +
                        ") is out of range (indices are 0-based)");
  };
  switch (base->shape) {
    case OShape::scalar:
      if (row != 0 || col != 0) return out_of_range();
      return value(std::move(base->expr), OShape::scalar);
    case OShape::vector:
      if (col != 0 || row < 0 || row >= ctx_.dim) return out_of_range();
      return value(make_member(std::move(base->expr), row, r), OShape::scalar);
    case OShape::row:
      if (row != 0 || col < 0 || col >= ctx_.dim) return out_of_range();
      return value(make_member(row_vector(*base, r), col, r), OShape::scalar);
    case OShape::matrix:
      if (row < 0 || col < 0 || row >= ctx_.dim || col >= ctx_.dim) return out_of_range();
      break;
    default:
      break;
  }
  return value(make_call("elem", e.name_range,
                         list(std::move(base->expr), make_number(row, std::to_string(row), r),
                              make_number(col, std::to_string(col), r)),
                         r),
               OShape::scalar);
}

std::optional<Converted> Converter::transpose(const OExpr& e) {
  auto a = operand(e.args[0]);
  if (!a) return std::nullopt;
  switch (a->shape) {
    case OShape::scalar:
      return a;
    case OShape::vector:
      return row(std::move(a->expr), false);
    case OShape::row:
      return value(row_vector(*a, e.range), OShape::vector);
    default:
      break;
  }
  return value(make_call("transpose", e.name_range, list(std::move(a->expr)), e.range), a->shape);
}

std::optional<Converted> Converter::logic(const OExpr& e, const FnInfo& f) {
  std::vector<ExprPtr> args;
  for (const OExpr& a : e.args) {
    auto c = run(a);
    if (!c) return std::nullopt;
    if (c->shape != OShape::scalar && c->shape != OShape::unknown)
      return error(a.range, "`" + e.text + "` takes scalars, not " + shape_word(c->shape));
    args.push_back(as_condition(std::move(*c)));
  }
  const SourceRange& r = e.range;
  if (f.target == "not")
    return value(make_unary(UnaryOp::not_, std::move(args[0]), r), OShape::scalar, true);
  BinaryOp op = f.target == "and"  ? BinaryOp::and_
                : f.target == "or" ? BinaryOp::or_
                                   : BinaryOp::ne;
  return value(make_binary(op, std::move(args[0]), std::move(args[1]), r), OShape::scalar, true);
}

std::optional<Converted> Converter::compare(const OExpr& e, const FnInfo& f) {
  OShape sa = OShape::unknown, sb = OShape::unknown;
  ExprPtr a = plain(e.args[0], &sa);
  ExprPtr b = plain(e.args[1], &sb);
  if (!a || !b) return std::nullopt;
  std::string_view t = f.target;
  bool equality = t == "==" || t == "!=";
  for (OShape s : {sa, sb})
    if (!equality && s != OShape::scalar && s != OShape::unknown)
      return error(e.range, "`" + e.text + "` compares scalars, not " + shape_word(s));
  BinaryOp op = t == "<"    ? BinaryOp::lt
                : t == ">"  ? BinaryOp::gt
                : t == "<=" ? BinaryOp::le
                : t == ">=" ? BinaryOp::ge
                : t == "==" ? BinaryOp::eq
                            : BinaryOp::ne;
  return value(make_binary(op, std::move(a), std::move(b), e.range), OShape::scalar, true);
}

std::optional<Converted> Converter::reduction(const OExpr& e, const FnInfo& f) {
  OShape s = OShape::unknown;
  ExprPtr a = plain(e.args[0], &s);
  if (!a) return std::nullopt;
  bool extreme = f.target == "max" || f.target == "min";
  if (extreme && s != OShape::scalar && s != OShape::unknown)
    return error(e.args[0].range,
                 "`" + e.text + "` takes a scalar, not " + std::string(shape_word(s)));
  return value(make_call(std::string(f.target), e.name_range, list(std::move(a)), e.range), s);
}

ExprPtr Converter::kernel_arg(const OExpr& e, const FnInfo& f) {
  std::string n = e.text;
  std::replace(n.begin(), n.end(), '.', '_');
  if (e.kind == OExpr::Kind::name && is_kernel_name(n)) {
    auto c = run(e);  // gives the Gaussian note
    return c ? std::move(c->expr) : nullptr;
  }
  EvalResult v = evaluate(e, ctx_.env);
  auto kernels = kernel_names();
  if (v.value && v.value->is_scalar()) {
    double x = v.value->v[0];
    if (x >= 0 && x < static_cast<double>(kernels.size()) && x == std::floor(x)) {
      std::string name(kernels[static_cast<std::size_t>(x)]);
      ctx_.report->entries.push_back({e.range.line, "kernel argument `" + e.source +
                                                        "` (the original's kernel index " +
                                                        std::to_string(static_cast<int>(x)) +
                                                        ") written as its name `" + name + "`"});
      OExpr named = e;
      named.kind = OExpr::Kind::name;
      named.text = name;
      auto c = run(named);
      return c ? std::move(c->expr) : nullptr;
    }
  }
  ctx_.diags->error(e.range, "the kernel argument of `" + std::string(f.key) +
                                 "` must be a kernel name (Wp22210 … Wp52230, We21010 … "
                                 "We21030) or its index 0–11");
  return nullptr;
}

std::optional<Converted> Converter::interaction(const OExpr& e, const FnInfo& f) {
  if (f.only_dim != 0 && ctx_.dim != f.only_dim)
    return error(e.name_range, "`" + e.text + "` is implemented (lib/" + std::string(f.module) +
                                   ".ntl) for " + std::to_string(f.only_dim) +
                                   "-dimensional cases only");
  std::vector<ExprPtr> args;
  std::vector<OShape> shapes;
  for (std::size_t k = 0; k < e.args.size(); ++k) {
    OShape s = OShape::scalar;
    args.push_back(static_cast<int>(k) == f.kernel_arg ? kernel_arg(e.args[k], f)
                                                       : plain(e.args[k], &s));
    if (!args.back()) return std::nullopt;
    shapes.push_back(s);
  }
  std::string module(f.module);
  if (std::find(ctx_.modules.begin(), ctx_.modules.end(), module) == ctx_.modules.end())
    ctx_.modules.push_back(module);
  if (!f.note.empty()) ctx_.note_once(std::string(f.note), e.range.line, std::string(f.note));
  std::string_view target = f.target;
  if (ctx_.dim == 2 && !f.target_2d.empty()) target = f.target_2d;
  return value(
      make_call(module + "." + std::string(target), e.name_range, std::move(args), e.range),
      interaction_shape(f, shapes, ctx_.dim));
}

}  // namespace naut::xml::detail
