#pragma once
/// The small value type sema annotates every expression with: a shape (with the case's
/// dimension for vectors and matrices) and a locality.
#include <cstdint>
#include <string>

namespace naut {

enum class Shape : std::uint8_t { unknown, boolean, scalar, vector, matrix };

/// Where a value lives. Ordered: combining two operands takes the larger locality.
enum class Locality : std::uint8_t {
  constant,      ///< known at compile time (folded)
  param,         ///< global, fixed during a run, overridable with --set
  global,        ///< global, may change each step (var, t, dt, reductions)
  per_particle,  ///< one value per particle (fields, r, id, gid)
  pair,          ///< depends on the neighbour j (only inside a pair body)
};

struct Type {
  Shape shape = Shape::unknown;
  std::uint8_t dim = 0;  ///< vector length / matrix order; 0 for scalars and booleans
  Locality locality = Locality::constant;

  static Type scalar(Locality l = Locality::constant) { return {Shape::scalar, 0, l}; }
  static Type boolean(Locality l = Locality::constant) { return {Shape::boolean, 0, l}; }
  static Type vector(int d, Locality l = Locality::constant) {
    return {Shape::vector, static_cast<std::uint8_t>(d), l};
  }
  static Type matrix(int d, Locality l = Locality::constant) {
    return {Shape::matrix, static_cast<std::uint8_t>(d), l};
  }
  bool known() const { return shape != Shape::unknown; }
  bool same_shape(const Type& o) const { return shape == o.shape && dim == o.dim; }
  /// Number of doubles in one value (1 for scalar/boolean, d for vector, d*d for matrix).
  int components() const {
    return shape == Shape::vector ? dim : shape == Shape::matrix ? dim * dim : 1;
  }
  friend bool operator==(const Type&, const Type&) = default;
};

/// "scalar", "vector", "matrix", "boolean" or "unknown" (for diagnostics).
inline std::string shape_name(Shape s) {
  switch (s) {
    case Shape::boolean:
      return "boolean";
    case Shape::scalar:
      return "scalar";
    case Shape::vector:
      return "vector";
    case Shape::matrix:
      return "matrix";
    default:
      return "unknown";
  }
}

inline std::string locality_name(Locality l) {
  switch (l) {
    case Locality::constant:
      return "constant";
    case Locality::param:
      return "parameter";
    case Locality::global:
      return "global";
    case Locality::per_particle:
      return "per-particle";
    default:
      return "pair";
  }
}

}  // namespace naut
