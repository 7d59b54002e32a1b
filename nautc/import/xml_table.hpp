#pragma once
/// The importer's one mapping table: every function of the original's catalogue (2017 form,
/// `pmExpression_parser`), what it becomes in .ntl, and the original's built-in names.
///
/// Needs: names as `function_key` spells them (lower case, `_` for `.`).
/// Guarantees: `find_function` knows every catalogue function; functions with no .ntl
/// equivalent are listed too (kind `none`, with the reason) so that the error can say why.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace naut::xml {

enum class FnKind : std::uint8_t {
  same,         ///< the .ntl built-in `target`, same arguments
  compare,      ///< lt gt lte gte eq neq → `< > <= >= == !=`
  logic,        ///< and or xor not
  special,      ///< translated by hand (if, elem, transpose, magnitude, cot, …)
  reduction,    ///< fsum fmean fmax fmin → sum mean max min
  integrator,   ///< euler predictor corrector verlet_r verlet_v
  interaction,  ///< a pair of a lib/ module: `module.target(...)`
  none,         ///< no .ntl equivalent: `note` says why
};

/// The shape of an interaction's result, from its arguments.
enum class ResultRule : std::uint8_t {
  none,
  like_arg,    ///< the shape of argument `shape_arg`
  gradient,    ///< scalar → vector, vector → matrix
  divergence,  ///< vector → scalar, matrix → vector
  vector,      ///< always a vector
  matrix,      ///< always a matrix
  square,      ///< scalar → scalar, vector → matrix (an outer product)
  scalar,      ///< always a scalar
  torque,      ///< a vector in 3-D, a scalar in 2-D
};

struct FnInfo {
  std::string_view key{};  ///< as function_key spells the original's name
  int min_args = 0, max_args = 0;
  FnKind kind = FnKind::none;
  std::string_view target{};  ///< .ntl name (for interactions: the pair inside `module`)
  std::string_view module{};  ///< interactions: the lib/ module
  int kernel_arg = -1;        ///< interactions: index of the kernel argument
  ResultRule result = ResultRule::none;
  int shape_arg = 0;
  std::string_view note{};       ///< none: why; others: what the report says about its use (if any)
  std::string_view target_2d{};  ///< interactions: the pair for a 2-D case, when it differs
  int only_dim = 0;  ///< interactions: lib/ implements it for this dimension only (0: any)
};

const FnInfo* find_function(std::string_view key);
std::span<const FnInfo> function_table();

/// The original's kernel names, in its index order (X: 0–11).
std::span<const std::string_view> kernel_names();
bool is_kernel_name(std::string_view name);

/// A built-in name of the original (r id gid dt pi true false e_i e_j e_k, kernel names, ASCII,
/// BINARY, periodic, symmetric, cutoff), also spelled with dots (`e.k`).
bool is_original_builtin(std::string_view name);

/// Why `name` cannot be used as a .ntl identifier as it is (a keyword, a built-in name or
/// function, a module name the importer may `use`), or nullopt when it can.
std::optional<std::string> ntl_reserved_reason(std::string_view name);

}  // namespace naut::xml
