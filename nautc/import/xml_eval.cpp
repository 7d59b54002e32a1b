#include "import/xml_eval.hpp"

#include <cmath>
#include <numbers>

#include "import/xml_table.hpp"

namespace naut::xml {

namespace {

struct Fail {
  std::string why;
  SourceRange where;
};

class Evaluator {
 public:
  explicit Evaluator(const EvalEnv& env) : env_(env) {}

  std::optional<Tensor> eval(const OExpr& e) {
    if (fail_) return std::nullopt;
    switch (e.kind) {
      case OExpr::Kind::number:
        return Tensor::scalar(e.number);
      case OExpr::Kind::name:
        return name(e);
      case OExpr::Kind::negate:
        return map1(e.args[0], [](double x) { return -x; });
      case OExpr::Kind::binary:
        return binary(e);
      case OExpr::Kind::tensor:
        return tensor(e);
      case OExpr::Kind::call:
        return call(e);
    }
    return std::nullopt;
  }

  std::optional<Fail> fail_;

 private:
  std::nullopt_t failure(const OExpr& e, std::string why) {
    if (!fail_) fail_ = Fail{std::move(why), e.range};
    return std::nullopt;
  }

  std::optional<Tensor> name(const OExpr& e) {
    std::string n = e.text;
    for (char& c : n)
      if (c == '.') c = '_';
    if (n == "pi") return Tensor::scalar(std::numbers::pi);
    if (n == "true" || n == "BINARY" || n == "symmetric") return Tensor::scalar(1);
    if (n == "false" || n == "ASCII" || n == "periodic") return Tensor::scalar(0);
    if (n == "cutoff") return Tensor::scalar(2);
    auto kernels = kernel_names();
    for (std::size_t k = 0; k < kernels.size(); ++k)
      if (kernels[k] == n) return Tensor::scalar(static_cast<double>(k));
    if (n == "e_i" || n == "e_j" || n == "e_k") {
      int axis = n[2] - 'i';
      if (env_.dim == 0) return failure(e, "`" + e.text + "` is not available here");
      if (axis >= env_.dim)
        return failure(e, "`" + e.text + "` needs " + std::to_string(axis + 1) + " dimensions");
      Tensor t;
      t.rows = env_.dim;
      t.v[axis] = 1;
      return t;
    }
    std::string why;
    if (env_.lookup) {
      auto v = env_.lookup(e.text, why);
      if (v) return v;
    }
    if (why.empty()) why = "unknown name `" + e.text + "`";
    return failure(e, why);
  }

  template <class F>
  std::optional<Tensor> map1(const OExpr& a, F f) {
    auto x = eval(a);
    if (!x) return std::nullopt;
    for (int k = 0; k < x->numel(); ++k) x->v[k] = f(x->v[k]);
    return x;
  }

  template <class F>
  std::optional<Tensor> map2(const OExpr& e, const OExpr& a, const OExpr& b, F f) {
    auto x = eval(a), y = eval(b);
    if (!x || !y) return std::nullopt;
    if (y->is_scalar() && !x->is_scalar()) {
      for (int k = 0; k < x->numel(); ++k) x->v[k] = f(x->v[k], y->v[0]);
      return x;
    }
    if (x->is_scalar() && !y->is_scalar()) {
      for (int k = 0; k < y->numel(); ++k) y->v[k] = f(x->v[0], y->v[k]);
      return y;
    }
    if (x->rows != y->rows || x->cols != y->cols) return failure(e, "tensor sizes do not match");
    for (int k = 0; k < x->numel(); ++k) x->v[k] = f(x->v[k], y->v[k]);
    return x;
  }

  std::optional<Tensor> product(const OExpr& e, const Tensor& x, const Tensor& y) {
    if (x.is_scalar() || y.is_scalar()) {
      Tensor out = x.is_scalar() ? y : x;
      double s = x.is_scalar() ? x.v[0] : y.v[0];
      for (int k = 0; k < out.numel(); ++k) out.v[k] *= s;
      return out;
    }
    if (x.cols != y.rows) return failure(e, "tensor sizes do not match for `*`");
    Tensor out;
    out.rows = x.rows;
    out.cols = y.cols;
    for (int i = 0; i < out.rows; ++i)
      for (int j = 0; j < out.cols; ++j) {
        double s = 0;
        for (int k = 0; k < x.cols; ++k) s += x.v[i * x.cols + k] * y.v[k * y.cols + j];
        out.v[i * out.cols + j] = s;
      }
    return out;
  }

  std::optional<Tensor> binary(const OExpr& e) {
    const OExpr &a = e.args[0], &b = e.args[1];
    switch (e.op) {
      case '+':
        return map2(e, a, b, [](double x, double y) { return x + y; });
      case '-':
        return map2(e, a, b, [](double x, double y) { return x - y; });
      case ':':
        return map2(e, a, b, [](double x, double y) { return x * y; });
      case '%':
        return map2(e, a, b, [](double x, double y) { return x / y; });
      default:
        break;
    }
    auto x = eval(a), y = eval(b);
    if (!x || !y) return std::nullopt;
    if (e.op == '*') return product(e, *x, *y);
    if (!y->is_scalar()) return failure(b, "the divisor or exponent must be a scalar");
    if (e.op == '/') {
      for (int k = 0; k < x->numel(); ++k) x->v[k] /= y->v[0];
      return x;
    }
    if (!x->is_scalar()) return failure(a, "`^` needs a scalar base here");
    return Tensor::scalar(std::pow(x->v[0], y->v[0]));
  }

  std::optional<Tensor> tensor(const OExpr& e) {
    Tensor t;
    t.rows = e.rows;
    t.cols = e.cols;
    if (t.numel() > 9) return failure(e, "tensors have at most 3×3 components");
    for (int k = 0; k < t.numel(); ++k) {
      auto c = eval(e.args[k]);
      if (!c) return std::nullopt;
      if (!c->is_scalar()) return failure(e.args[k], "a tensor component must be a scalar");
      t.v[k] = c->v[0];
    }
    return t;
  }

  std::optional<Tensor> call(const OExpr& e);
  std::optional<Tensor> call_special(const OExpr& e, const std::string& f);

  const EvalEnv& env_;
};

double sgn(double x) {
  return (x > 0) - (x < 0);
}

std::optional<Tensor> Evaluator::call(const OExpr& e) {
  std::string f = function_key(e.text);
  const auto& a = e.args;
  using D = double;
  auto one = [&](auto fn) -> std::optional<Tensor> {
    if (a.size() != 1) return failure(e, "`" + e.text + "` takes 1 argument");
    return map1(a[0], fn);
  };
  auto two = [&](auto fn) -> std::optional<Tensor> {
    if (a.size() != 2) return failure(e, "`" + e.text + "` takes 2 arguments");
    return map2(e, a[0], a[1], fn);
  };
  if (f == "abs") return one([](D x) { return std::abs(x); });
  if (f == "sqrt") return one([](D x) { return std::sqrt(x); });
  if (f == "exp") return one([](D x) { return std::exp(x); });
  if (f == "log") return one([](D x) { return std::log(x); });
  if (f == "sin") return one([](D x) { return std::sin(x); });
  if (f == "cos") return one([](D x) { return std::cos(x); });
  if (f == "tan") return one([](D x) { return std::tan(x); });
  if (f == "cot") return one([](D x) { return 1 / std::tan(x); });
  if (f == "asin") return one([](D x) { return std::asin(x); });
  if (f == "acos") return one([](D x) { return std::acos(x); });
  if (f == "atan") return one([](D x) { return std::atan(x); });
  if (f == "acot") return one([](D x) { return std::atan(1 / x); });
  if (f == "sinh") return one([](D x) { return std::sinh(x); });
  if (f == "cosh") return one([](D x) { return std::cosh(x); });
  if (f == "tanh") return one([](D x) { return std::tanh(x); });
  if (f == "coth") return one([](D x) { return 1 / std::tanh(x); });
  if (f == "sgn") return one([](D x) { return sgn(x); });
  if (f == "floor") return one([](D x) { return std::floor(x); });
  if (f == "trunc") return one([](D x) { return std::trunc(x); });
  if (f == "not") return one([](D x) { return D(x == 0); });
  if (f == "atan2") return two([](D y, D x) { return std::atan2(y, x); });
  if (f == "min") return two([](D x, D y) { return std::min(x, y); });
  if (f == "max") return two([](D x, D y) { return std::max(x, y); });
  if (f == "mod") return two([](D x, D y) { return x - std::floor(x / y) * y; });
  if (f == "lt") return two([](D x, D y) { return D(x < y); });
  if (f == "gt") return two([](D x, D y) { return D(x > y); });
  if (f == "lte") return two([](D x, D y) { return D(x <= y); });
  if (f == "gte") return two([](D x, D y) { return D(x >= y); });
  if (f == "and") return two([](D x, D y) { return D(x != 0 && y != 0); });
  if (f == "or") return two([](D x, D y) { return D(x != 0 || y != 0); });
  if (f == "xor") return two([](D x, D y) { return D((x != 0) != (y != 0)); });
  return call_special(e, f);
}

std::optional<Tensor> Evaluator::call_special(const OExpr& e, const std::string& f) {
  const auto& a = e.args;
  if ((f == "eq" || f == "neq") && a.size() == 2) {
    auto x = eval(a[0]), y = eval(a[1]);
    if (!x || !y) return std::nullopt;
    bool same = x->rows == y->rows && x->cols == y->cols;
    for (int k = 0; same && k < x->numel(); ++k) same = x->v[k] == y->v[k];
    return Tensor::scalar(f == "eq" ? same : !same);
  }
  if (f == "if" && a.size() == 3) {
    auto c = eval(a[0]);
    if (!c) return std::nullopt;
    return eval(c->v[0] != 0 ? a[1] : a[2]);
  }
  if (f == "magnitude" && a.size() == 1) {
    auto x = eval(a[0]);
    if (!x) return std::nullopt;
    double s = 0;
    for (int k = 0; k < x->numel(); ++k) s += x->v[k] * x->v[k];
    return Tensor::scalar(std::sqrt(s));
  }
  if (f == "transpose" && a.size() == 1) {
    auto x = eval(a[0]);
    if (!x) return std::nullopt;
    Tensor t;
    t.rows = x->cols;
    t.cols = x->rows;
    for (int i = 0; i < x->rows; ++i)
      for (int j = 0; j < x->cols; ++j) t.v[j * t.cols + i] = x->v[i * x->cols + j];
    return t;
  }
  if (f == "elem" && a.size() == 3) {
    auto x = eval(a[0]), i = eval(a[1]), j = eval(a[2]);
    if (!x || !i || !j) return std::nullopt;
    int row = static_cast<int>(i->v[0]), col = static_cast<int>(j->v[0]);
    if (row < 0 || col < 0 || row >= x->rows || col >= x->cols)
      return failure(e, "`elem` index out of range");
    return Tensor::scalar(x->v[row * x->cols + col]);
  }
  return failure(e, "`" + e.text + "(...)` is not a constant");
}

}  // namespace

EvalResult evaluate(const OExpr& e, const EvalEnv& env) {
  Evaluator ev(env);
  EvalResult r;
  r.value = ev.eval(e);
  if (ev.fail_) {
    r.value.reset();
    r.error = ev.fail_->why;
    r.where = ev.fail_->where;
  } else if (!r.value) {
    r.error = "not a constant";
    r.where = e.range;
  }
  return r;
}

}  // namespace naut::xml
