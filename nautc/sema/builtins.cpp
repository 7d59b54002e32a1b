#include "sema/builtins.hpp"

#include <array>

namespace naut::sema {

namespace {

using R = BuiltinRule;
constexpr std::array table = {
    Builtin{"abs", 1, R::elementwise1, false},
    Builtin{"sqrt", 1, R::elementwise1, false},
    Builtin{"cbrt", 1, R::elementwise1, false},
    Builtin{"exp", 1, R::elementwise1, false},
    Builtin{"log", 1, R::elementwise1, false},
    Builtin{"log10", 1, R::elementwise1, false},
    Builtin{"sin", 1, R::elementwise1, false},
    Builtin{"cos", 1, R::elementwise1, false},
    Builtin{"tan", 1, R::elementwise1, false},
    Builtin{"asin", 1, R::elementwise1, false},
    Builtin{"acos", 1, R::elementwise1, false},
    Builtin{"atan", 1, R::elementwise1, false},
    Builtin{"sinh", 1, R::elementwise1, false},
    Builtin{"cosh", 1, R::elementwise1, false},
    Builtin{"tanh", 1, R::elementwise1, false},
    Builtin{"floor", 1, R::elementwise1, false},
    Builtin{"ceil", 1, R::elementwise1, false},
    Builtin{"round", 1, R::elementwise1, false},
    Builtin{"sign", 1, R::elementwise1, false},
    Builtin{"atan2", 2, R::elementwise2, false},
    Builtin{"pow", 2, R::elementwise2, false},
    Builtin{"min", 2, R::elementwise2, false},
    Builtin{"max", 2, R::elementwise2, false},
    Builtin{"mod", 2, R::elementwise2, false},
    Builtin{"clamp", 3, R::clamp, false},
    Builtin{"emul", 2, R::emul, false},
    Builtin{"ediv", 2, R::emul, false},
    Builtin{"dot", 2, R::dot, false},
    Builtin{"cross", 2, R::cross, false},
    Builtin{"perp", 1, R::perp, false},
    Builtin{"norm", 1, R::norm, false},
    Builtin{"normalize", 1, R::normalize, false},
    Builtin{"outer", 2, R::outer, false},
    Builtin{"transpose", 1, R::matrix_unary, false},
    Builtin{"inverse", 1, R::matrix_unary, false},
    Builtin{"trace", 1, R::matrix_scalar, false},
    Builtin{"det", 1, R::matrix_scalar, false},
    Builtin{"eigvals", 1, R::matrix_vector, false},
    Builtin{"identity", 0, R::identity, false},
    Builtin{"if", 3, R::if_, false},
    Builtin{"rand", 2, R::rand, false},
    Builtin{"elem", 3, R::elem, false},
    Builtin{"euler", 3, R::integrator, false},
    Builtin{"predictor", 3, R::integrator, false},
    Builtin{"corrector", 3, R::integrator, false},
    Builtin{"verlet_r", 4, R::verlet_r, false},
    Builtin{"verlet_v", 3, R::integrator, false},
    Builtin{"kernel", 3, R::kernel, false},
    Builtin{"kernel_deriv", 3, R::kernel, false},
    Builtin{"kernel_deriv_over_d", 3, R::kernel, false},
    Builtin{"sum", 1, R::reduce_sum, true},
    Builtin{"mean", 1, R::reduce_sum, true},
    Builtin{"max", 1, R::reduce_extremum, true},
    Builtin{"min", 1, R::reduce_extremum, true},
};

}  // namespace

std::span<const Builtin> builtin_table() {
  return table;
}

const Builtin* find_builtin(std::string_view name, int arity) {
  for (const auto& b : table)
    if (b.name == name && b.arity == arity) return &b;
  return nullptr;
}

bool is_builtin_function(std::string_view name) {
  for (const auto& b : table)
    if (b.name == name) return true;
  return false;
}

std::string_view builtin_arity_text(std::string_view name) {
  if (name == "max" || name == "min") return "takes 1 argument (a reduction) or 2 arguments";
  for (const auto& b : table) {
    if (b.name != name) continue;
    switch (b.arity) {
      case 0:
        return "takes no arguments";
      case 1:
        return "takes 1 argument";
      case 2:
        return "takes 2 arguments";
      case 3:
        return "takes 3 arguments";
      default:
        return "takes 4 arguments";
    }
  }
  return "is not a built-in function";
}

bool is_integrator(std::string_view name) {
  const Builtin* b = find_builtin(name, name == "verlet_r" ? 4 : 3);
  return b && (b->rule == R::integrator || b->rule == R::verlet_r);
}

}  // namespace naut::sema
