#pragma once
/// The state the sema passes share: the program being checked, the diagnostic sink, the scopes
/// (one per module) and side tables the passes fill for each other. Internal to sema.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ast/program.hpp"
#include "diag/diagnostics.hpp"
#include "sema/sema.hpp"

namespace naut::sema {

/// What a name in a scope denotes.
enum class EntityKind : std::uint8_t { none, symbol, function, pair, module, particle_set };
struct Entity {
  EntityKind kind = EntityKind::none;
  int index = -1;  ///< symbol / function / pair / module index; particle set: its position
  SourceRange decl;
};

/// One module's names (the case is module 0).
struct Scope {
  std::string name;                     ///< module name ("" for the case)
  std::vector<int> uses;                ///< indices into Program::modules, in `use` order
  std::set<std::string> failed_uses;    ///< `use`d names that could not be loaded (reported)
  std::map<std::string, Entity> names;  ///< own declarations by their unqualified name
  std::string qualify(const std::string& n) const { return name.empty() ? n : name + "." + n; }
};

/// Where the subtree of a pair instance came from: a parameter used without [i]/[j].
struct ParamOrigin {
  int instance = -1;
  int param = -1;
  SourceRange use;  ///< the parameter's use in the pair body
};

struct SymbolInfo {
  int module = -1;  ///< -1 for built-ins, kernels and lets
  int order = -1;   ///< declaration order within its module
  enum class State : std::uint8_t { untyped, typing, typed } state = State::untyped;
  bool fold_done = false;
};

class Context {
 public:
  Context(ast::Program& p, SourceManager& s, Diagnostics& d, const SemaOptions& o)
      : program(p), sources(s), diags(d), opts(o) {}

  ast::Program& program;
  SourceManager& sources;
  Diagnostics& diags;
  const SemaOptions& opts;

  int dim = 3;                   ///< the case's dimension (3 when missing or invalid)
  bool dim_known = false;        ///< false: skip checks against the dimension
  std::vector<Scope> scopes;     ///< parallel to program.modules
  std::vector<SymbolInfo> info;  ///< parallel to program.symbols
  std::vector<int> function_module, pair_module;  ///< parallel to functions / pairs
  std::vector<bool> function_used, pair_used;     ///< parallel to functions / pairs
  std::map<std::string, int, std::less<>>
      builtins;  ///< r id gid t dt pi e_x e_y e_z r_ij d_ij n_ij
  std::unordered_map<const ast::Expr*, ParamOrigin> param_origins;
  std::vector<int> equation_lhs;  ///< per step equation: its LHS symbol, -1 when invalid
  std::vector<double> cell_size;  ///< per axis, when the domain's cell folds (else empty)

  /// Reports unless the same message at the same range was already reported (a fn body is
  /// checked once per call). Returns whether it was reported (attach notes only then).
  bool error(SourceRange range, const std::string& message);
  bool warning(SourceRange range, const std::string& message);
  /// Whether an error was reported (by sema or before it).
  bool has_errors() const;
  /// A note for the diagnostic reported last.
  void note(SourceRange range, const std::string& message);
  /// While checking a fn expansion: errors reported outside the call's own range (in the fn
  /// body) get a note pointing at the call.
  void enter_call(const std::string& callee, SourceRange call) { calls_.push_back({call, callee}); }
  void leave_call() { calls_.pop_back(); }
  /// An error about the whole file `path` (printed `PATH: error: …`).
  void error_at_file(const std::string& path, const std::string& message);
  /// Hands everything reported to `diags`, ordered by file and position (file-level errors
  /// last), each diagnostic followed by its notes. Called once, at the end of analyze().
  void flush();

  int add_symbol(ast::Symbol symbol, int module, int order);
  /// The Symbol for kernel name `name` (created on first use); -1 when it is not a kernel name.
  int kernel_symbol(const std::string& name);
  /// The module a fn/pair body or declaration of module `m` reads names from.
  const Scope& scope(int m) const { return scopes[static_cast<std::size_t>(m)]; }
  const std::string& case_path() const;
  /// The range of the case item holding `node` (a DomainDecl, RunDecl, …); empty if none.
  SourceRange item_range(const void* node) const;

 private:
  struct Pending {
    Severity severity = Severity::error;
    SourceRange range;
    std::string message;
    std::string file;  ///< error_at_file's path
    std::vector<std::pair<SourceRange, std::string>> notes;
    std::optional<std::pair<SourceRange, std::string>> call;  ///< printed after the notes
  };
  bool add(Severity s, SourceRange range, const std::string& message);
  std::vector<Pending> pending_;
  std::vector<std::pair<SourceRange, std::string>> calls_;
  std::set<std::string> reported_;
  std::map<std::string, int, std::less<>> kernels_;
};

}  // namespace naut::sema
