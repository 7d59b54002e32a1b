// The Verlet list's reach: the largest interaction radius when every neighbour pass has a
// constant one and the grid leaves a skin (runtime/nrt/verlet.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "codegen/gen.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

using lower::Loop;
using lower::LoopKind;

/// min or max over the components of the domain's cell size.
std::string cell_extreme(const Gen& g, const char* op) {
  std::string s = "s.info().domain.cell[0]";
  for (int a = 1; a < g.p.dimensions; ++a)
    s = fmt::format("nrt::{}({}, s.info().domain.cell[{}])", op, s, a);
  return s;
}

namespace {

/// The value of a constant expression per component (numbers, consts, vectors, negation and
/// + - * /, a scalar broadcast to `dims`), or empty when it does not fold here.
std::vector<double> fold_const(const ast::Program& p, const ast::Expr& e, int dims) {
  using Values = std::vector<double>;
  if (const auto* n = std::get_if<ast::NumberLit>(&e.node)) return Values{n->value};
  if (std::holds_alternative<ast::NameRef>(e.node)) {
    const int k = lower::symbol_of(p, e);
    if (k < 0 || p.symbols[k].kind != ast::SymbolKind::const_ || !p.symbols[k].value) return {};
    const ast::ConstValue& v = *p.symbols[k].value;
    if (v.type.shape == Shape::scalar) return Values{v.v[0]};
    if (v.type.shape != Shape::vector) return {};
    return Values(v.v.begin(), v.v.begin() + dims);
  }
  if (const auto* l = std::get_if<ast::VectorLit>(&e.node)) {
    Values out;
    for (const auto& x : l->elems) {
      Values c = x ? fold_const(p, *x, dims) : Values{};
      if (c.size() != 1) return {};
      out.push_back(c[0]);
    }
    return out;
  }
  if (const auto* u = std::get_if<ast::Unary>(&e.node)) {
    Values c =
        u->op == ast::UnaryOp::neg && u->operand ? fold_const(p, *u->operand, dims) : Values{};
    for (double& x : c) x = -x;
    return c;
  }
  const auto* b = std::get_if<ast::Binary>(&e.node);
  if (!b || !b->lhs || !b->rhs || b->op > ast::BinaryOp::div) return {};
  Values x = fold_const(p, *b->lhs, dims), y = fold_const(p, *b->rhs, dims);
  if (x.empty() || y.empty() || (x.size() != y.size() && x.size() != 1 && y.size() != 1)) return {};
  Values out(std::max(x.size(), y.size()));
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double a = x[x.size() == 1 ? 0 : k], c = y[y.size() == 1 ? 0 : k];
    out[k] = b->op == ast::BinaryOp::add   ? a + c
             : b->op == ast::BinaryOp::sub ? a - c
             : b->op == ast::BinaryOp::mul ? a * c
                                           : a / c;
  }
  return out;
}

const ast::Expr* domain_value(const ast::Program& p, const char* key) {
  if (!p.domain) return nullptr;
  for (const auto& e : p.domain->entries)
    if (e.key.name == key) return e.value.get();
  return nullptr;
}

/// False when the skin folds at compile time and is not positive: the smallest grid cell width
/// (the runtime's (max - min) / floor((max - min) / cell)) minus the largest radius.
bool skin_may_be_positive(const ast::Program& p, const std::vector<const ast::Expr*>& radii) {
  const int dims = p.dimensions;
  const ast::Expr *lo = domain_value(p, "min"), *hi = domain_value(p, "max"),
                  *cell = domain_value(p, "cell");
  if (!lo || !hi || !cell) return true;
  auto axes = [&](const ast::Expr& e) {
    std::vector<double> v = fold_const(p, e, dims);
    if (v.size() == 1) v.assign(dims, v[0]);
    return v;
  };
  const std::vector<double> a = axes(*lo), b = axes(*hi), c = axes(*cell);
  if (a.size() != std::size_t(dims) || b.size() != a.size() || c.size() != a.size()) return true;
  double width = std::numeric_limits<double>::infinity(), cell_min = width;
  for (int k = 0; k < dims; ++k) {
    const double cells = std::max(1.0, std::floor((b[k] - a[k]) / c[k] + 1e-9));
    width = std::min(width, (b[k] - a[k]) / cells);
    cell_min = std::min(cell_min, c[k]);
  }
  double reach = 0.0;
  for (const ast::Expr* r : radii) {
    const std::vector<double> v = r ? fold_const(p, *r, dims) : std::vector<double>{cell_min};
    if (v.size() != 1) return true;
    reach = std::max(reach, v[0]);
  }
  return width - reach > 0.0;
}

}  // namespace

std::string verlet_reach(const Gen& g) {
  const auto& lp = g.lp;
  if (!g.opt.verlet || !lp.fused || !lp.has_pairs) return "";
  std::vector<std::string> radii;
  std::vector<const ast::Expr*> exprs;  // nullptr: `within cell`
  for (const auto& st : lp.stages) {
    const auto* l = std::get_if<Loop>(&st);
    if (!l || l->kind != LoopKind::cells) continue;
    for (const auto& s : l->sums) {
      const auto& in = g.p.pair_instances.at(s.instance);
      std::string text;
      if (in.within_kind == ast::WithinKind::cell) {
        text = cell_extreme(g, "min");
        exprs.push_back(nullptr);
      } else if (in.within_kind == ast::WithinKind::expr && in.within &&
                 in.within->type.locality <= Locality::param) {
        text = g.ex.emit(*in.within, ExprContext{});
        exprs.push_back(in.within.get());
      } else {
        return "";  // a radius that changes during the run or per pair: no common bound
      }
      if (std::find(radii.begin(), radii.end(), text) == radii.end()) radii.push_back(text);
    }
  }
  // particles that never move keep their first list whatever the skin
  if (radii.empty() || (lp.writes_r && !skin_may_be_positive(g.p, exprs))) return "";
  std::string reach = radii[0];
  for (std::size_t k = 1; k < radii.size(); ++k)
    reach = fmt::format("nrt::max({}, {})", reach, radii[k]);
  return reach;
}

void emit_verlet_accessor(Gen& g) {
  g.w.blank();
  g.w.line("// ---- the Verlet pair list: kept across position updates while within its skin");
  g.w.directive("#if NRT_FLAVOUR_MPI");
  g.w.directive(
      "#error \"this source keeps a Verlet list (serial runtime only): write it with nautc "
      "--mpi\"");
  g.w.directive("#endif");
  g.w.open(fmt::format("nrt::VerletList<{}>& verlet() {{", g.p.dimensions));
  g.w.line(fmt::format("static nrt::VerletList<{}> L;", g.p.dimensions));
  g.w.line("return L;");
  g.w.close();
}

bool verlet_self(const Gen& g) {
  for (const auto& st : g.lp.stages) {
    const auto* l = std::get_if<Loop>(&st);
    if (!l || l->kind != LoopKind::cells) continue;
    for (const auto& s : l->sums)
      if (g.p.pair_instances.at(s.instance).including_self) return true;
  }
  return false;
}

}  // namespace naut::codegen
