#pragma once
/// A checked case: the parsed modules plus what sema derived from them (symbol table,
/// resolved calls, folded constants, pair and fn instances). Lowering reads only this.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ast/ast.hpp"

namespace naut::ast {

/// A folded value: up to a 3x3 matrix, row-major.
struct ConstValue {
  Type type;
  std::array<double, 9> v{};
  double scalar() const { return v[0]; }
};

enum class SymbolKind : std::uint8_t {
  const_,   ///< folded; Symbol::value is set
  param,    ///< overridable global; Symbol::value holds the default when it folds
  var,      ///< global mutable (dt is one)
  field,    ///< per particle
  builtin,  ///< r id gid t pi e_x e_y e_z and pair-body names r_ij d_ij n_ij
  kernel,   ///< a kernel name; Symbol::value holds its kernel id (see sema/kernels.hpp)
  let,      ///< a `let` of a pair instance
  module,   ///< a `use`d module name (only for qualified lookup)
};

struct Symbol {
  std::string name;  ///< as referenced in the case ("dem.E0" for a module's symbol)
  SymbolKind kind = SymbolKind::var;
  Type type;         ///< shape and locality
  SourceRange decl;  ///< where it was declared (empty for built-ins)
  std::optional<ConstValue> value;
  const Expr* init = nullptr;  ///< initial value (var, param, field)
  bool antisymmetric = false;  ///< fields only
  bool implicit = false;       ///< declared by the compiler (e.g. default `var dt`)
  bool used = false;
  bool written = false;  ///< assigned by an equation
};

/// A `pair` call with its parameters substituted by the call's arguments: every per-particle
/// leaf is a PairRef (field at i or j) or NameRef to r/id/gid at i; globals are NameRefs;
/// `let`s become Symbols of kind let. Types are annotated.
struct PairInstance {
  int pair = -1;  ///< index into Program::pairs
  const Call* call = nullptr;
  struct Let {
    int symbol = -1;
    ExprPtr value;
  };
  std::vector<Let> lets;
  WithinKind within_kind = WithinKind::cell;
  ExprPtr within;  ///< radius, when within_kind == expr
  bool including_self = false;
  ExprPtr sum;   ///< the summand
  ExprPtr plus;  ///< per-particle term at i, may be null
  Type result;
};

struct Program {
  std::vector<Module> modules;  ///< [0] is the case; then `use`d modules in load order
  int dimensions = 0;
  std::vector<Symbol> symbols;
  std::vector<const FnDecl*> functions;
  std::vector<const PairDecl*> pairs;
  std::vector<PairInstance> pair_instances;
  // Convenience pointers into modules[0] (null when absent):
  const DomainDecl* domain = nullptr;
  const StepDecl* step = nullptr;
  const RunDecl* run = nullptr;
  const OutputDecl* output = nullptr;
  const Seed* seed = nullptr;
  std::vector<const ParticlesDecl*> particle_sets;
  int find(const std::string& name) const {
    for (int k = 0; k < static_cast<int>(symbols.size()); ++k)
      if (symbols[k].name == name) return k;
    return -1;
  }
};

}  // namespace naut::ast
