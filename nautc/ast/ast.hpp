#pragma once
/// The abstract syntax tree of a `.ntl` file: plain structs in closed std::variants, each
/// node with a source range. Both front ends (the ANTLR parser and the XML importer) build
/// it; sema annotates it in place (Expr::type, NameRef::symbol, Call::target); the printer
/// writes it back as `.ntl`.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ast/type.hpp"
#include "diag/source.hpp"

namespace naut::ast {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// ---------------------------------------------------------------- expressions

struct NumberLit {
  double value = 0;
  std::string spelling;  ///< as written (the printer keeps it); empty: print `value` exactly
};
struct BoolLit {
  bool value = false;
};
/// A plain name: a symbol, a built-in (`r`, `t`, `pi`, `e_x`, kernel names, …) or a
/// pair-body name (`r_ij`, `d_ij`, `n_ij`, a `let`).
struct NameRef {
  std::string name;
  int symbol = -1;  ///< sema: index into Program::symbols, -1 while unresolved / not a symbol
};
enum class Side : std::uint8_t { i, j };
/// `X[i]` or `X[j]`, only inside a pair body.
struct PairRef {
  std::string name;
  Side side = Side::i;
  int symbol = -1;  ///< sema
};
/// `base.member`: a component (`v.x`) or a module-qualified name (`dem.E0`); sema decides.
struct Member {
  ExprPtr base;
  std::string member;
  SourceRange member_range;
};
enum class UnaryOp : std::uint8_t { neg, not_ };
struct Unary {
  UnaryOp op = UnaryOp::neg;
  ExprPtr operand;
};
enum class BinaryOp : std::uint8_t { add, sub, mul, div, pow, lt, le, gt, ge, eq, ne, and_, or_ };
struct Binary {
  BinaryOp op = BinaryOp::add;
  ExprPtr lhs, rhs;
};
/// `c ? a : b`
struct Conditional {
  ExprPtr cond, then_expr, else_expr;
};
/// What a call resolves to (sema fills it).
enum class CallKind : std::uint8_t {
  unresolved,
  builtin,    ///< math, vector algebra, rand, integrators, kernels, if: Call::builtin names it
  reduction,  ///< sum / mean / max / min with one argument
  function,   ///< a user `fn`
  pair,       ///< a `pair` interaction
};
struct Call {
  std::string callee;  ///< as written, dotted when module-qualified: "dem.hertz"
  SourceRange callee_range;
  std::vector<ExprPtr> args;
  CallKind kind = CallKind::unresolved;  ///< sema
  std::string builtin;  ///< sema: canonical built-in name ("euler", "sum", "kernel", …)
  int target = -1;      ///< sema: index into Program::functions / Program::pairs
  int instance = -1;    ///< sema: pair calls: index into Program::pair_instances
  ExprPtr expansion;    ///< sema: fn calls: the body with the arguments substituted, checked
};
/// `[a, b, c]`; a matrix literal is a VectorLit whose elements are all VectorLits.
struct VectorLit {
  std::vector<ExprPtr> elems;
};

struct Expr {
  std::variant<NumberLit, BoolLit, NameRef, PairRef, Member, Unary, Binary, Conditional, Call,
               VectorLit>
      node;
  SourceRange range;
  Type type;  ///< sema
};

template <class T>
ExprPtr make_expr(T node, SourceRange range) {
  auto e = std::make_unique<Expr>();
  e->node = std::move(node);
  e->range = range;
  return e;
}

// ---------------------------------------------------------------- declarations

/// A name with where it was written.
struct Ident {
  std::string name;
  SourceRange range;
};

struct Dimensions {
  int value = 0;
};
struct Use {
  Ident module;
};
struct Seed {
  ExprPtr value;
};
enum class GlobalKind : std::uint8_t { const_, param, var };
struct Binding {
  Ident name;
  ExprPtr value;
};
/// `const X = E`, `param X = E`, `var X = E, Y = E`.
struct GlobalDecl {
  GlobalKind kind = GlobalKind::var;
  std::vector<Binding> items;
};
struct FieldDecl {
  Ident name;
  std::optional<Shape> shape;  ///< as declared; sema fills Program's symbol type
  ExprPtr init;
  bool antisymmetric = false;
};
/// One `key = value` line of `domain { … }`: cell, min, max, boundary. A boundary value is a
/// NameRef (`symmetric`) or a VectorLit of NameRefs.
struct DomainEntry {
  Ident key;
  ExprPtr value;
};
struct DomainDecl {
  std::vector<DomainEntry> entries;
};
struct NamedArg {
  Ident name;
  ExprPtr value;
};
enum class SetSource : std::uint8_t { lattice, file, snapshot };
struct ParticlesDecl {
  Ident name;
  SetSource source = SetSource::lattice;
  std::vector<NamedArg> args;  ///< lattice: origin, size, spacing
  std::string path;            ///< file / snapshot, as written (unescaped)
  SourceRange path_range;
  ExprPtr gid;  ///< optional
};
struct FnDecl {
  Ident name;
  std::vector<Ident> params;
  ExprPtr body;
};
struct LetStmt {
  Ident name;
  ExprPtr value;
  SourceRange range;
};
enum class WithinKind : std::uint8_t { expr, cell, all };
struct PairDecl {
  Ident name;
  std::vector<Ident> params;
  Shape result = Shape::scalar;  ///< as declared
  SourceRange result_range;
  WithinKind within_kind = WithinKind::cell;
  ExprPtr within;  ///< when within_kind == expr
  bool including_self = false;
  std::vector<LetStmt> lets;
  ExprPtr sum;
  ExprPtr plus;  ///< optional
};
struct Equation {
  std::optional<Ident> name;
  Ident lhs;
  ExprPtr rhs;
  ExprPtr where;  ///< optional
  SourceRange range;
  std::vector<std::string> comments;  ///< full-line comments before it, without `//`
};
struct StepDecl {
  std::vector<Equation> equations;
};
enum class RunKind : std::uint8_t { until_time, steps };
struct RunDecl {
  RunKind kind = RunKind::until_time;
  ExprPtr value;
};
struct OutputDecl {
  ExprPtr every;
  std::optional<Ident> format;  ///< vtk, vtk_binary, hdf5, none
  std::vector<Ident> fields;    ///< empty: all
};

using ItemNode = std::variant<Dimensions, Use, Seed, GlobalDecl, FieldDecl, DomainDecl,
                              ParticlesDecl, FnDecl, PairDecl, StepDecl, RunDecl, OutputDecl>;
struct Item {
  ItemNode node;
  SourceRange range;
  std::vector<std::string> comments;  ///< full-line comments before it, without `//`
};

/// A comment as written: `// …` (without the line break) or `/* … */`.
struct Comment {
  std::string text;
  SourceRange range;
  bool trailing = false;  ///< code precedes it on its first line
};

/// One parsed file: the case or a `use`d module.
struct Module {
  std::string name;  ///< module name (file stem); the case's own file stem for the case
  std::uint32_t file = 0;
  std::vector<Item> items;
  /// Every comment of the file in source order (the parser fills it; the printer puts each
  /// back by its position and then ignores Item/Equation::comments, which the importer uses).
  std::vector<Comment> comments;
};

}  // namespace naut::ast
