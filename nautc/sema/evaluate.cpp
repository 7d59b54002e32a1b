#include "sema/evaluate.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

#include "nrt/linalg.hpp"
#include "sema/kernels.hpp"

namespace naut::sema {

namespace {

using ast::ConstValue;
using ast::Expr;
using Opt = std::optional<ConstValue>;

ConstValue scalar(double x) {
  ConstValue c;
  c.type = Type::scalar();
  c.v[0] = x;
  return c;
}
ConstValue boolean(bool b) {
  ConstValue c;
  c.type = Type::boolean();
  c.v[0] = b ? 1 : 0;
  return c;
}
ConstValue tensor(Type t) {
  ConstValue c;
  c.type = t;
  c.type.locality = Locality::constant;
  return c;
}
bool is_scalar(const ConstValue& c) {
  return c.type.shape == Shape::scalar;
}
int n_of(const ConstValue& c) {
  return c.type.components();
}
double at(const ConstValue& m, int r, int c) {
  return m.v[static_cast<std::size_t>(r * m.type.dim + c)];
}

/// a op b component-wise, with a scalar broadcast to the other operand's shape.
ConstValue zip(const ConstValue& a, const ConstValue& b,
               const std::function<double(double, double)>& f) {
  ConstValue out = tensor(is_scalar(a) ? b.type : a.type);
  for (int k = 0; k < n_of(out); ++k) {
    const double x = is_scalar(a) ? a.v[0] : a.v[static_cast<std::size_t>(k)];
    const double y = is_scalar(b) ? b.v[0] : b.v[static_cast<std::size_t>(k)];
    out.v[static_cast<std::size_t>(k)] = f(x, y);
  }
  return out;
}
ConstValue map(ConstValue a, const std::function<double(double)>& f) {
  for (int k = 0; k < n_of(a); ++k)
    a.v[static_cast<std::size_t>(k)] = f(a.v[static_cast<std::size_t>(k)]);
  return a;
}

double determinant(const ConstValue& m) {
  const int d = m.type.dim;
  if (d == 1) return at(m, 0, 0);
  if (d == 2) return at(m, 0, 0) * at(m, 1, 1) - at(m, 0, 1) * at(m, 1, 0);
  return at(m, 0, 0) * (at(m, 1, 1) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 1)) -
         at(m, 0, 1) * (at(m, 1, 0) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 0)) +
         at(m, 0, 2) * (at(m, 1, 0) * at(m, 2, 1) - at(m, 1, 1) * at(m, 2, 0));
}

ConstValue inverse(const ConstValue& m, double det) {
  const int d = m.type.dim;
  ConstValue out = tensor(m.type);
  auto set = [&](int r, int c, double x) { out.v[static_cast<std::size_t>(r * d + c)] = x / det; };
  if (d == 1) {
    set(0, 0, 1);
  } else if (d == 2) {
    set(0, 0, at(m, 1, 1));
    set(0, 1, -at(m, 0, 1));
    set(1, 0, -at(m, 1, 0));
    set(1, 1, at(m, 0, 0));
  } else {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
        set(r, c, at(m, r1, c1) * at(m, r2, c2) - at(m, r1, c2) * at(m, r2, c1));
      }
  }
  return out;
}

/// eigvals() of a constant matrix, with the runtime's own code (nrt/linalg.hpp).
template <int D>
ConstValue eigenvalues_of(const ConstValue& a) {
  nrt::Mat<D> m{};
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) m.m[r][c] = a.v[static_cast<std::size_t>(r * D + c)];
  const nrt::Vec<D> e = nrt::eigvals(m);
  ConstValue out;
  out.type = Type::vector(D);
  for (int k = 0; k < D; ++k) out.v[static_cast<std::size_t>(k)] = e.c[k];
  return out;
}
std::optional<ConstValue> eigenvalues(const ConstValue& a) {
  switch (a.type.dim) {
    case 1:
      return eigenvalues_of<1>(a);
    case 2:
      return eigenvalues_of<2>(a);
    case 3:
      return eigenvalues_of<3>(a);
    default:
      return std::nullopt;
  }
}

class Evaluator {
 public:
  Evaluator(Context& ctx, const EvalOptions& opts) : ctx_(ctx), opts_(opts) {}

  Opt eval(const Expr& e) {
    Opt v = std::visit([&](const auto& n) { return node(e, n); }, e.node);
    if (!v) return v;
    for (int k = 0; k < n_of(*v); ++k)
      if (!std::isfinite(v->v[static_cast<std::size_t>(k)]))
        return fail(e, "this constant expression overflows (its value is not finite)");
    return v;
  }

 private:
  Opt fail(const Expr& e, const std::string& message) {
    if (opts_.report) ctx_.error(e.range, message);
    return std::nullopt;
  }

  Opt node(const Expr&, const ast::NumberLit& n) { return scalar(n.value); }
  Opt node(const Expr&, const ast::BoolLit& b) { return boolean(b.value); }
  Opt node(const Expr&, const ast::PairRef&) { return std::nullopt; }
  Opt node(const Expr&, const ast::NameRef& n) {
    if (n.symbol < 0) return std::nullopt;
    return fold_symbol(ctx_, n.symbol, EvalOptions{false, opts_.params});
  }
  Opt node(const Expr&, const ast::Member& m) {
    Opt b = m.base ? eval(*m.base) : std::nullopt;
    if (!b || b->type.shape != Shape::vector || m.member.size() != 1) return std::nullopt;
    const int k = m.member[0] - 'x';
    if (k < 0 || k >= b->type.dim) return std::nullopt;
    return scalar(b->v[static_cast<std::size_t>(k)]);
  }
  Opt node(const Expr&, const ast::Unary& u) {
    Opt a = u.operand ? eval(*u.operand) : std::nullopt;
    if (!a) return a;
    if (u.op == ast::UnaryOp::not_) return boolean(a->v[0] == 0);
    return map(*a, [](double x) { return -x; });
  }
  Opt node(const Expr& e, const ast::Binary& b);
  Opt node(const Expr&, const ast::Conditional& c) {
    Opt k = c.cond ? eval(*c.cond) : std::nullopt;
    if (!k) return k;
    const auto& branch = k->v[0] != 0 ? c.then_expr : c.else_expr;
    return branch ? eval(*branch) : std::nullopt;
  }
  Opt node(const Expr& e, const ast::Call& c);
  Opt node(const Expr&, const ast::VectorLit& v) {
    std::vector<ConstValue> elems;
    for (const auto& x : v.elems) {
      Opt a = x ? eval(*x) : std::nullopt;
      if (!a) return a;
      elems.push_back(*a);
    }
    const int n = static_cast<int>(elems.size());
    if (n == 0 || n > 3) return std::nullopt;
    if (elems[0].type.shape == Shape::scalar) {
      ConstValue out = tensor(Type::vector(n));
      for (int k = 0; k < n; ++k)
        out.v[static_cast<std::size_t>(k)] = elems[static_cast<std::size_t>(k)].v[0];
      return out;
    }
    ConstValue out = tensor(Type::matrix(n));
    for (const auto& row : elems)
      if (row.type.shape != Shape::vector || row.type.dim != n) return std::nullopt;
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < n; ++k)
        out.v[static_cast<std::size_t>(r * n + k)] =
            elems[static_cast<std::size_t>(r)].v[static_cast<std::size_t>(k)];
    return out;
  }

  Opt arithmetic(const Expr& e, ast::BinaryOp op, const ConstValue& a, const ConstValue& b);
  Opt multiply(const ConstValue& a, const ConstValue& b);
  Opt call_math(const Expr& e, const std::string& name, const std::vector<ConstValue>& a);
  Opt call_unary(const Expr& e, const std::string& name, const ConstValue& a);
  Opt call_binary(const Expr& e, const std::string& name, const ConstValue& a, const ConstValue& b);
  Opt call_vector(const std::string& name, const std::vector<ConstValue>& a);

  Context& ctx_;
  EvalOptions opts_;
};

Opt Evaluator::node(const Expr& e, const ast::Binary& b) {
  if (!b.lhs || !b.rhs) return std::nullopt;
  Opt x = eval(*b.lhs);
  if (!x) return x;
  if (b.op == ast::BinaryOp::and_ && x->v[0] == 0) return boolean(false);
  if (b.op == ast::BinaryOp::or_ && x->v[0] != 0) return boolean(true);
  Opt y = eval(*b.rhs);
  if (!y) return y;
  switch (b.op) {
    case ast::BinaryOp::and_:
    case ast::BinaryOp::or_:
      return boolean(y->v[0] != 0);
    case ast::BinaryOp::lt:
      return boolean(x->v[0] < y->v[0]);
    case ast::BinaryOp::le:
      return boolean(x->v[0] <= y->v[0]);
    case ast::BinaryOp::gt:
      return boolean(x->v[0] > y->v[0]);
    case ast::BinaryOp::ge:
      return boolean(x->v[0] >= y->v[0]);
    case ast::BinaryOp::eq:
    case ast::BinaryOp::ne: {
      bool same = true;
      for (int k = 0; k < n_of(*x); ++k)
        same = same && x->v[static_cast<std::size_t>(k)] == y->v[static_cast<std::size_t>(k)];
      return boolean(same == (b.op == ast::BinaryOp::eq));
    }
    default:
      return arithmetic(e, b.op, *x, *y);
  }
}

Opt Evaluator::arithmetic(const Expr& e, ast::BinaryOp op, const ConstValue& a,
                          const ConstValue& b) {
  const auto& bin = std::get<ast::Binary>(e.node);
  switch (op) {
    case ast::BinaryOp::add:
      return zip(a, b, std::plus<>());
    case ast::BinaryOp::sub:
      return zip(a, b, std::minus<>());
    case ast::BinaryOp::mul:
      return multiply(a, b);
    case ast::BinaryOp::div:
      if (b.v[0] == 0) return fail(*bin.rhs, "division by zero");
      return zip(a, b, std::divides<>());
    default: {
      const double x = a.v[0], y = b.v[0];
      if (x == 0 && y < 0) return fail(e, "zero raised to a negative power");
      if (x < 0 && std::floor(y) != y)
        return fail(e, "a negative number raised to a non-integer power");
      return scalar(std::pow(x, y));
    }
  }
}

Opt Evaluator::multiply(const ConstValue& a, const ConstValue& b) {
  if (is_scalar(a) || is_scalar(b)) return zip(a, b, std::multiplies<>());
  const int d = a.type.dim;
  if (a.type.shape != Shape::matrix || b.type.dim != d) return std::nullopt;
  ConstValue out = tensor(b.type);
  const int cols = b.type.shape == Shape::matrix ? d : 1;
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < cols; ++c) {
      double s = 0;
      for (int k = 0; k < d; ++k) s += at(a, r, k) * b.v[static_cast<std::size_t>(k * cols + c)];
      out.v[static_cast<std::size_t>(r * cols + c)] = s;
    }
  return out;
}

Opt Evaluator::node(const Expr& e, const ast::Call& c) {
  if (c.kind == ast::CallKind::function) return c.expansion ? eval(*c.expansion) : std::nullopt;
  if (c.kind != ast::CallKind::builtin) return std::nullopt;
  if (c.builtin == "kernel" || c.builtin == "kernel_deriv" || c.builtin == "kernel_deriv_over_d") {
    auto id = c.args.size() == 3 && c.args[0] ? kernel_of(ctx_, *c.args[0]) : std::nullopt;
    auto k = id ? kernel_from_id(*id) : std::nullopt;
    Opt d = k ? eval(*c.args[1]) : std::nullopt;
    Opt r = d ? eval(*c.args[2]) : std::nullopt;
    if (!r) return r;
    if (r->v[0] <= 0) return fail(*c.args[2], c.builtin + "() needs a positive support radius");
    const double d0 = std::fabs(d->v[0]);
    return scalar(c.builtin == "kernel"         ? kernel_value(*k, d0, r->v[0])
                  : c.builtin == "kernel_deriv" ? kernel_derivative(*k, d0, r->v[0])
                                                : kernel_derivative_over_d(*k, d0, r->v[0]));
  }
  std::vector<ConstValue> args;
  for (const auto& a : c.args) {
    Opt v = a ? eval(*a) : std::nullopt;
    if (!v) return v;
    args.push_back(*v);
  }
  return call_math(e, c.builtin, args);
}

Opt Evaluator::call_math(const Expr& e, const std::string& name, const std::vector<ConstValue>& a) {
  if (name == "if") return a[0].v[0] != 0 ? a[1] : a[2];
  if (name == "identity") {
    ConstValue out = tensor(Type::matrix(ctx_.dim));
    for (int k = 0; k < ctx_.dim; ++k) out.v[static_cast<std::size_t>(k * ctx_.dim + k)] = 1;
    return out;
  }
  if (name == "clamp") {
    ConstValue lo = zip(a[0], a[1], [](double x, double l) { return x < l ? l : x; });
    return zip(lo, a[2], [](double x, double h) { return x > h ? h : x; });
  }
  if (name == "elem") {
    const int r = static_cast<int>(a[1].v[0]), c = static_cast<int>(a[2].v[0]);
    const int cols = a[0].type.shape == Shape::matrix ? a[0].type.dim : 1;
    if (r < 0 || c < 0 || r >= a[0].type.dim || c >= cols) return std::nullopt;
    return scalar(a[0].v[static_cast<std::size_t>(r * cols + c)]);
  }
  if (a.size() == 1 && a[0].type.shape != Shape::matrix && a[0].type.shape != Shape::vector)
    return call_unary(e, name, a[0]);
  if (Opt v = call_vector(name, a)) return v;
  if (name == "det" || name == "inverse") {
    const double det = determinant(a[0]);
    if (name == "det") return scalar(det);
    if (det == 0) return fail(e, "inverse() of a singular matrix");
    return inverse(a[0], det);
  }
  if (a.size() == 1) return call_unary(e, name, a[0]);
  if (a.size() == 2) return call_binary(e, name, a[0], a[1]);
  return std::nullopt;
}

Opt Evaluator::call_vector(const std::string& name, const std::vector<ConstValue>& a) {
  const ConstValue& x = a[0];
  const int d = x.type.dim;
  auto v = [&](const ConstValue& c, int k) { return c.v[static_cast<std::size_t>(k)]; };
  const bool with_matrix =
      a.size() == 2 && (x.type.shape == Shape::matrix || a[1].type.shape == Shape::matrix);
  if (name == "dot" && with_matrix && x.type.shape == Shape::vector)  // v^T M = M^T v
    return multiply(*call_vector("transpose", {a[1]}), x);
  if ((name == "dot" && with_matrix) || (name == "outer" && (is_scalar(x) || is_scalar(a[1]))))
    return multiply(x, a[1]);
  if (name == "dot" || name == "norm") {
    const ConstValue& y = name == "dot" ? a[1] : x;
    double s = 0;
    for (int k = 0; k < d; ++k) s += v(x, k) * v(y, k);
    return scalar(name == "dot" ? s : std::sqrt(s));
  }
  if (name == "normalize") {
    double s = 0;
    for (int k = 0; k < d; ++k) s += v(x, k) * v(x, k);
    const double n = std::sqrt(s);
    return n == 0 ? x : map(x, [n](double c) { return c / n; });
  }
  if (name == "cross" && d == 3) {
    const ConstValue& y = a[1];
    ConstValue out = tensor(x.type);
    for (int k = 0; k < 3; ++k)
      out.v[static_cast<std::size_t>(k)] =
          v(x, (k + 1) % 3) * v(y, (k + 2) % 3) - v(x, (k + 2) % 3) * v(y, (k + 1) % 3);
    return out;
  }
  if (name == "perp" && d == 2) {
    ConstValue out = tensor(x.type);
    out.v[0] = -v(x, 1);
    out.v[1] = v(x, 0);
    return out;
  }
  if (name == "outer") {
    ConstValue out = tensor(Type::matrix(d));
    for (int r = 0; r < d; ++r)
      for (int c = 0; c < d; ++c) out.v[static_cast<std::size_t>(r * d + c)] = v(x, r) * v(a[1], c);
    return out;
  }
  if (name == "eigvals") return eigenvalues(x);
  if (name == "transpose" || name == "trace") {
    ConstValue out = tensor(x.type);
    double tr = 0;
    for (int r = 0; r < d; ++r) {
      tr += at(x, r, r);
      for (int c = 0; c < d; ++c) out.v[static_cast<std::size_t>(c * d + r)] = at(x, r, c);
    }
    return name == "trace" ? scalar(tr) : out;
  }
  return std::nullopt;
}

Opt Evaluator::call_unary(const Expr& e, const std::string& name, const ConstValue& a) {
  using F = double (*)(double);
  static const std::pair<const char*, F> plain[] = {
      {"abs", [](double x) { return std::fabs(x); }},
      {"cbrt", [](double x) { return std::cbrt(x); }},
      {"exp", [](double x) { return std::exp(x); }},
      {"sin", [](double x) { return std::sin(x); }},
      {"cos", [](double x) { return std::cos(x); }},
      {"tan", [](double x) { return std::tan(x); }},
      {"atan", [](double x) { return std::atan(x); }},
      {"sinh", [](double x) { return std::sinh(x); }},
      {"cosh", [](double x) { return std::cosh(x); }},
      {"tanh", [](double x) { return std::tanh(x); }},
      {"floor", [](double x) { return std::floor(x); }},
      {"ceil", [](double x) { return std::ceil(x); }},
      {"round", [](double x) { return std::round(x); }},
      {"sign", [](double x) { return x > 0   ? 1.0
                                     : x < 0 ? -1.0
                                             : 0.0; }},
      {"sqrt", [](double x) { return std::sqrt(x); }},
      {"log", [](double x) { return std::log(x); }},
      {"log10", [](double x) { return std::log10(x); }},
      {"asin", [](double x) { return std::asin(x); }},
      {"acos", [](double x) { return std::acos(x); }},
  };
  for (int k = 0; k < n_of(a); ++k) {
    const double x = a.v[static_cast<std::size_t>(k)];
    if (name == "sqrt" && x < 0)
      return fail(e, "sqrt() of a negative number (" + format_number(x) + ")");
    if ((name == "log" || name == "log10") && x <= 0)
      return fail(e, name + "() of a number that is not positive (" + format_number(x) + ")");
    if ((name == "asin" || name == "acos") && std::fabs(x) > 1)
      return fail(e, name + "() of a number outside [-1, 1] (" + format_number(x) + ")");
  }
  for (const auto& [n, f] : plain)
    if (name == n) return map(a, f);
  return std::nullopt;
}

Opt Evaluator::call_binary(const Expr& e, const std::string& name, const ConstValue& a,
                           const ConstValue& b) {
  if (name == "min") return zip(a, b, [](double x, double y) { return x < y ? x : y; });
  if (name == "max") return zip(a, b, [](double x, double y) { return x > y ? x : y; });
  if (name == "atan2") return zip(a, b, [](double y, double x) { return std::atan2(y, x); });
  if (name == "emul") return zip(a, b, std::multiplies<>());
  bool bad = false;
  if (name == "mod" || name == "ediv") {
    ConstValue out = zip(a, b, [&](double x, double y) {
      bad = bad || y == 0;
      return name == "mod" ? x - std::floor(x / y) * y : x / y;
    });
    if (bad) return fail(e, name == "mod" ? "mod() by zero" : "division by zero in ediv()");
    return out;
  }
  if (name == "pow") {
    ConstValue out = zip(a, b, [&](double x, double y) {
      bad = bad || (x == 0 && y < 0) || (x < 0 && std::floor(y) != y);
      return std::pow(x, y);
    });
    if (bad) return fail(e, "pow() of a negative or zero base with an invalid exponent");
    return out;
  }
  return std::nullopt;
}

}  // namespace

std::optional<ast::ConstValue> fold_symbol(Context& ctx, int k, const EvalOptions& opts) {
  ast::Symbol& s = ctx.program.symbols[static_cast<std::size_t>(k)];
  SymbolInfo& info = ctx.info[static_cast<std::size_t>(k)];
  const bool foldable =
      s.kind == ast::SymbolKind::const_ || (s.kind == ast::SymbolKind::param && opts.params);
  if (s.kind == ast::SymbolKind::kernel || s.kind == ast::SymbolKind::builtin) return s.value;
  if (!foldable) return std::nullopt;
  if (s.value || info.fold_done || !s.init) return s.value;
  info.fold_done = true;  // also guards against cycles
  const bool params = opts.params || s.kind == ast::SymbolKind::param;
  Opt v = Evaluator(ctx, EvalOptions{opts.report, params}).eval(*s.init);
  if (v) {
    v->type.locality = s.kind == ast::SymbolKind::const_ ? Locality::constant : Locality::param;
    s.value = v;
  } else if (!opts.report) {
    info.fold_done = false;  // a later reporting fold tells why
  }
  return s.value;
}

std::optional<ast::ConstValue> evaluate(Context& ctx, const ast::Expr& e, const EvalOptions& opts) {
  return Evaluator(ctx, opts).eval(e);
}

std::optional<int> kernel_of(const Context& ctx, const ast::Expr& e, int depth) {
  if (depth > 64) return std::nullopt;
  if (auto* n = std::get_if<ast::NameRef>(&e.node); n && n->symbol >= 0) {
    const ast::Symbol& s = ctx.program.symbols[static_cast<std::size_t>(n->symbol)];
    if (s.kind == ast::SymbolKind::kernel && s.value) return static_cast<int>(s.value->v[0]);
    if (s.kind == ast::SymbolKind::const_ && s.init && s.init != &e)
      return kernel_of(ctx, *s.init, depth + 1);
    return std::nullopt;
  }
  if (auto* c = std::get_if<ast::Call>(&e.node); c && c->expansion)
    return kernel_of(ctx, *c->expansion, depth + 1);
  return std::nullopt;
}

std::optional<int> kernel_of(const Context& ctx, const ast::Expr& e) {
  return kernel_of(ctx, e, 0);
}

std::vector<double> fold_per_axis(Context& ctx, const ast::Expr& e) {
  auto v =
      e.type.known() && e.type.locality == Locality::constant ? evaluate(ctx, e) : std::nullopt;
  if (!v || (v->type.shape != Shape::scalar && v->type.shape != Shape::vector)) return {};
  std::vector<double> out(static_cast<std::size_t>(ctx.dim), v->v[0]);
  if (v->type.shape == Shape::vector)
    for (int k = 0; k < ctx.dim && k < v->type.dim; ++k)
      out[static_cast<std::size_t>(k)] = v->v[static_cast<std::size_t>(k)];
  return out;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace naut::sema
