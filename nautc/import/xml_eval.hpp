#pragma once
/// Constant evaluation of an OExpr, as the original evaluates a value once at load time: for the
/// entries the importer needs as numbers (domain, grids, gid, boundary, output_format, file_start,
/// elem indices, kernel indices).
///
/// Needs: an EvalEnv whose `lookup` gives the value of a workspace name (nullopt: unknown / not
/// constant).
/// Guarantees: a value (a tensor of at most 3×3, row-major) or an error message saying why the
/// expression is not a constant number, with the range of the offending part.
#include <array>
#include <functional>
#include <optional>
#include <string>

#include "import/xml_expr.hpp"

namespace naut::xml {

struct Tensor {
  int rows = 1, cols = 1;
  std::array<double, 9> v{};
  bool is_scalar() const { return rows == 1 && cols == 1; }
  int numel() const { return rows * cols; }
  static Tensor scalar(double x) {
    Tensor t;
    t.v[0] = x;
    return t;
  }
};

struct EvalEnv {
  int dim = 0;  ///< 0 while unknown: e_i, e_j, e_k are not available
  std::function<std::optional<Tensor>(const std::string& name, std::string& why)> lookup;
};

struct EvalResult {
  std::optional<Tensor> value;
  std::string error;  ///< when !value
  SourceRange where;  ///< when !value
};

EvalResult evaluate(const OExpr& e, const EvalEnv& env);

}  // namespace naut::xml
