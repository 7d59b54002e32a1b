#pragma once
/// The catalogue of built-in functions: canonical names, arities and shape rules. The shape pass
/// types calls with it; the code generator reads the canonical name from `Call::builtin` (set for
/// CallKind::builtin and CallKind::reduction) and maps it to the runtime function.
///
/// Canonical names (= the spelling in the language). "T" is scalar, vector or matrix; "s" a
/// scalar; "v" a vector of the case's dimension; "M" a matrix; "b" a boolean:
///
///   element-wise, T → T:     abs sqrt cbrt exp log log10 sin cos tan asin acos atan sinh cosh tanh
///                            floor ceil round sign
///   element-wise, (T, T) → T or (T, s) / (s, T) → T:   atan2 pow min max mod
///   clamp(T, lo, hi) → T     lo and hi: T or s
///   emul(T, T) → T, ediv(T, T) → T                      (element-wise product / quotient)
///   dot(v, v) → s   cross(v, v) → v (3-D only)   perp(v) → v (2-D only: [-v.y, v.x])
///   norm(v) → s   normalize(v) → v (zero stays zero)   outer(v, v) → M
///   transpose(M) → M   trace(M) → s   det(M) → s   inverse(M) → M   identity() → M
///   if(b, T, T) → T          (both branches evaluated; like `c ? a : b`)
///   rand(s, s) → s           per-particle; uniform in [lo, hi), keyed by seed, id, call site, step
///   elem(M, row, col) → s    row/col constant integers (0-based); elem(v, row, 0) for a vector
///   euler(x, x_dot, dt), predictor(x, x_dot, dt): x + x_dot*dt
///   corrector(x, x_dot, dt): x⁽¹⁾ + x_dot*dt (x⁽¹⁾: x before its last assignment; x is a
///                            field, var or r)
///   verlet_r(r, v, a, dt): r + v*dt + a*dt²/2
///   verlet_v(v, a, dt): v + (a + a⁽¹⁾)*dt/2 (a⁽¹⁾: a before its last assignment; a is a field
///                            or var)
///   kernel(K, d, R), kernel_deriv(K, d, R), kernel_deriv_over_d(K, d, R) → s   K a kernel name
///   (constant; see kernels.hpp) reductions (CallKind::reduction, one argument): sum(T) → T,
///   mean(T) → T, max(s) → s,
///                            min(s) → s; global (deterministic over all real particles)
///
/// Integrators appear only in step equations (never in pair bodies); rand and reductions never in
/// pair bodies or pair arguments.
#include <span>
#include <string_view>

namespace naut::sema {

enum class BuiltinRule : unsigned char {
  elementwise1,    ///< T → T
  elementwise2,    ///< (T, T), (T, s), (s, T) → T
  clamp,           ///< (T, T|s, T|s) → T
  emul,            ///< (T, T) → T
  dot,             ///< (v, v) → s
  cross,           ///< (v, v) → v, 3-D only
  perp,            ///< v → v, 2-D only
  norm,            ///< v → s
  normalize,       ///< v → v
  outer,           ///< (v, v) → M
  matrix_unary,    ///< M → M (transpose, inverse)
  matrix_scalar,   ///< M → s (trace, det)
  matrix_vector,   ///< M → v (eigvals: the symmetric part's eigenvalues, ascending)
  identity,        ///< () → M
  if_,             ///< (b, T, T) → T
  rand,            ///< (s, s) → s, per-particle
  elem,            ///< (M|v, s, s) → s
  integrator,      ///< (T, T, s) → T: euler predictor corrector verlet_v
  verlet_r,        ///< (T, T, T, s) → T
  kernel,          ///< (K, s, s) → s
  reduce_sum,      ///< T → T, global (sum, mean)
  reduce_extremum  ///< s → s, global (max, min)
};

struct Builtin {
  std::string_view name;  ///< canonical name (Call::builtin)
  int arity;
  BuiltinRule rule;
  bool reduction;  ///< CallKind::reduction rather than CallKind::builtin
};

/// Every entry; `max` and `min` appear twice (arity 1: reductions, arity 2: element-wise).
std::span<const Builtin> builtin_table();
/// The entry for `name` called with `arity` arguments; null if none.
const Builtin* find_builtin(std::string_view name, int arity);
/// Whether any entry has this name (a user may not declare it).
bool is_builtin_function(std::string_view name);
/// "takes 2 arguments" / "takes 1 argument (a reduction) or 2 arguments" for arity errors.
std::string_view builtin_arity_text(std::string_view name);
bool is_integrator(std::string_view name);

}  // namespace naut::sema
