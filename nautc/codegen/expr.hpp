#pragma once
/// Expressions of a checked case as C++ (internal to codegen).
///
/// Needs: the LoopProgram (hoisted pair sums, reductions, rand sites) and a context saying where
/// the expression is evaluated. Guarantees: every case name is mangled (codegen::mangle), shapes
/// follow the sema types (a scalar assigned to a vector or matrix is splat), and nothing in the
/// output allocates or calls through a pointer.
#include <map>
#include <set>
#include <string>

#include "lower/ir.hpp"

namespace naut::codegen {

/// Common subexpressions of one per-particle equation (fn expansions repeat whole subtrees:
/// dem.wall's normal force appears three times): a first emission with `counting` set records
/// every non-trivial subexpression's text; then each repeated one becomes a temporary, and
/// emission with `names` filled writes the temporary instead of the subtree.
struct Cse {
  bool counting = false;
  std::map<std::string, std::pair<int, const ast::Expr*>> seen;  ///< text -> count, first node
  /// The texts seen at least once outside a branch of a conditional (evaluated at every
  /// particle): only those become temporaries, so a term needed only where a condition holds
  /// (a wall's contact force) is still computed only there.
  std::set<std::string> unconditional;
  std::map<std::string, std::string> names;  ///< text -> its temporary
};

/// Where an expression is evaluated.
struct ExprContext {
  enum class Where { global, particle, pair };
  Where where = Where::global;
  /// Field symbol → C++ lvalue of its current value at i when it is not `P.f_x[i]` (a buffered
  /// write earlier in the same loop).
  const std::map<int, std::string>* current = nullptr;
  /// Per-particle symbol → the C++ array holding its values at j when it is not `P.f_x` (the
  /// MPI ring pass reads r and one scalar from the block of another rank: `b.r`, `b.m`).
  const std::map<int, std::string>* at_j = nullptr;
  bool user_dt = false;            ///< `dt` reads the user's dt (G.dt), not this step's (s.dt)
  bool inline_reductions = false;  ///< reductions not hoisted by lowering are computed in place
  bool setup = false;              ///< in Case::init: params read through s.param
  Cse* cse = nullptr;              ///< common-subexpression bookkeeping (nullptr: none)
  /// In the pair body of a lane-split all-pairs pass (nrt::for_each_other with a Q): x^-(k+½)
  /// is `Q.qpow(x, q)`, and `a / x^(k+½)`, `a / sqrt(x)` are `a * Q.qpow(x, q)` (nrt/rsqrt.hpp:
  /// no square root or division per pair; within 2 ulp, not bit-identical to the IEEE path).
  bool lane_rsqrt = false;
  /// In a pair body: `X[j]` reads at i and `X[i]` at j (the same term seen from the other end);
  /// in a per-particle expression: the values at j.
  bool swap_sides = false;
  /// Inside a branch of `c ? a : b` or `if(c, a, b)` (Cse::unconditional).
  bool in_branch = false;
  /// Nodes written as the given text instead (a pass that visits each pair once writes a
  /// summand without its one-sided factors: they become "1.0").
  const std::map<const ast::Expr*, std::string>* replace = nullptr;
};

class ExprEmitter {
 public:
  explicit ExprEmitter(const lower::LoopProgram& lp);

  std::string emit(const ast::Expr& e, const ExprContext& ctx) const;
  /// `e` itself (never replaced by a temporary at its root; its subtrees may be): the
  /// definition of a common subexpression's temporary.
  std::string emit_definition(const ast::Expr& e, const ExprContext& ctx) const {
    return emit_node(e, ctx);
  }
  /// `e` converted to `target` (scalar → vector/matrix splat).
  std::string emit_as(const ast::Expr& e, const Type& target, const ExprContext& ctx) const;

  /// The current value of a per-particle symbol at i (honours ExprContext::current).
  std::string at_i(int symbol, const ExprContext& ctx) const {
    return particle_value(symbol, "i", ctx);
  }

  // ---- names
  std::string value_type(const Type& t) const;  ///< double, V, M, bool
  std::string field_array(int symbol) const;    ///< P.f_x, P.r, P.id, P.gid
  std::string history(int symbol) const;        ///< P.h_x or G.h_x
  std::string global(int symbol) const;         ///< G.g_x or G.dt
  std::string constant(int symbol) const;       ///< c_x
  std::string let(int symbol) const;            ///< l_x
  std::string sum_local(int id) const { return numbered("s", id); }
  std::string sum_array(int id) const { return numbered("S.s", id); }
  std::string buffer(int symbol) const;  ///< S.b_x
  std::string reduction(int id) const { return numbered("red", id); }
  /// prefix followed by the number (e.g. "s3").
  static std::string numbered(const char* prefix, int id) {
    std::string s(prefix);
    s += std::to_string(id);
    return s;
  }
  /// `e` as a C++ integer expression of type `type` (a plain literal when it is a known integer).
  std::string integer(const ast::Expr& e, const char* type, const ExprContext& ctx) const;
  /// A folded constant value as a C++ literal of its shape.
  std::string const_value(const ast::ConstValue& v) const;
  /// The kernel struct for a kernel id ("nrt::kernels::cubic<3>").
  static std::string kernel_struct(int id);

 private:
  std::string emit_node(const ast::Expr& e, const ExprContext& ctx) const;
  std::string name_ref(int symbol, const std::string& spelled, const ExprContext& ctx) const;
  std::string particle_value(int symbol, const char* index, const ExprContext& ctx) const;
  std::string call(const ast::Expr& e, const ast::Call& c, const ExprContext& ctx) const;
  std::string builtin(const ast::Expr& e, const ast::Call& c, const ExprContext& ctx) const;
  std::string integrator(const std::string& b, const ast::Call& c, const ExprContext& ctx) const;
  std::string kernel_call(const std::string& b, const ast::Call& c, const ExprContext& ctx) const;
  std::string pair_call(const ast::Call& c, const ExprContext& ctx) const;
  std::string reduction_call(const ast::Call& c, const ExprContext& ctx) const;
  std::string binary(const ast::Binary& b, const ExprContext& ctx) const;
  /// `(cond ? a : b)`, the branches emitted with ExprContext::in_branch.
  std::string choice(const ast::Expr& e, const ast::Expr& cond, const ast::Expr& a,
                     const ast::Expr& b, const ExprContext& ctx) const;
  bool known_number(const ast::Expr& e, double& v) const;
  int half_power(const ast::Expr& e, const ast::Expr** base) const;
  std::string divide(const std::string& l, const ast::Expr& rhs, const ExprContext& ctx) const;
  std::string vector_chain(const ast::Expr& e, const ExprContext& ctx) const;
  std::string vector_lit(const ast::Expr& e, const ast::VectorLit& v, const ExprContext& ctx) const;
  std::string args(const ast::Call& c, const ExprContext& ctx) const;
  int int_arg(const ast::Expr& e) const;

  const lower::LoopProgram& lp_;
  const ast::Program& p_;
};

}  // namespace naut::codegen
