// All-pairs passes that visit each unordered pair once (Newton's third law): the sums' terms are
// proved symmetric or antisymmetric in i and j (lower/symmetry.hpp), each term goes to i and,
// with its sign, to j (nrt/half_pairs.hpp). The pass's tail equations follow in their own loop
// (step.cpp), which reads the sums from the HalfSum arrays (emit_half_values).
#include <fmt/format.h>

#include <cassert>
#include <map>
#include <set>

#include "codegen/gen.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

using lower::Parity;
using Where = ExprContext::Where;

namespace {

const ast::PairInstance& instance_of(const Gen& g, const lower::PairSum& s) {
  return g.p.pair_instances.at(s.instance);
}

std::string callee_comment(const ast::PairInstance& in) {
  return comment_text(in.call ? in.call->callee : "pair");
}

/// One sum's lets and term, given to i (its lane) and to j (+term or -term).
void half_body(Gen& g, const lower::PairSum& s, Parity parity) {
  Writer& w = g.w;
  const auto& in = instance_of(g, s);
  assert(in.sum && "internal compiler error: a pair sum without a summand");
  ExprContext c;
  c.where = Where::pair;
  c.lane_rsqrt = true;
  g.line_directive(in.sum->range);
  w.open("{  // " + callee_comment(in));
  for (const auto& l : in.lets) {
    const ast::Symbol& sym = g.p.symbols.at(l.symbol);
    w.line(fmt::format("const {} {} = {};", g.ex.value_type(sym.type), g.ex.let(l.symbol),
                       g.ex.emit_as(*l.value, sym.type, c)));
  }
  const std::string type = g.ex.value_type(s.type);
  w.line(fmt::format("const {} term = {};", type, g.ex.emit_as(*in.sum, s.type, c)));
  w.line(fmt::format("Q.add({}_l, term);", g.ex.sum_local(s.id)));
  w.line(fmt::format("Q.{}(H{}, j, term);", parity == Parity::antisymmetric ? "sub_at" : "add_at",
                     s.id));
  w.close();
}

}  // namespace

void emit_half_pass(Gen& g, const lower::Loop& loop, const std::vector<Parity>& parity) {
  assert(parity.size() == loop.sums.size() && "internal compiler error: a parity per sum");
  Writer& w = g.w;
  bool need_n = false, need_d = false;
  for (const auto& s : loop.sums) {
    need_n = need_n || instance_uses(g.p, instance_of(g, s), "n_ij");
    need_d = need_d || need_n || instance_uses(g.p, instance_of(g, s), "d_ij");
  }
  w.line("// each unordered pair once: the term goes to i and, by its symmetry, +term or -term");
  w.line("// to j (nrt/half_pairs.hpp: tiles in a fixed round-robin order, the same on any thread");
  w.line("// count); the equations follow in a loop of their own");
  for (std::size_t k = 0; k < loop.sums.size(); ++k) {
    const auto& s = loop.sums[k];
    w.line(fmt::format("nrt::HalfSum<{}> H{}(n);  // {}: {}", g.ex.value_type(s.type), s.id,
                       callee_comment(instance_of(g, s)),
                       parity[k] == Parity::antisymmetric ? "antisymmetric" : "symmetric"));
  }
  w.open("nrt::half_pairs(n, [&](const int i, const int jb, const int je) {");
  for (const auto& s : loop.sums)
    w.line(fmt::format("alignas(64) nrt::Lanes<{}> {}_l = {{}};", g.ex.value_type(s.type),
                       g.ex.sum_local(s.id)));
  w.line("const V r_i = P.r[i];");
  w.open("nrt::for_each_in(jb, je, [&](const int j, int, auto& Q) {");
  w.line("const V r_ij = X.at(j) - r_i;");
  w.line("const double d2 = nrt::dot(r_ij, r_ij);");
  if (need_d) w.line("const double d_ij = std::sqrt(d2);");
  if (need_n) w.line("const V n_ij = d_ij > 0.0 ? r_ij / d_ij : V{};");
  for (std::size_t k = 0; k < loop.sums.size(); ++k) half_body(g, loop.sums[k], parity[k]);
  w.close("});");
  for (const auto& s : loop.sums)
    w.line(fmt::format("H{0}.add(i, nrt::lane_total<{1}>({2}_l));", s.id, g.ex.value_type(s.type),
                       g.ex.sum_local(s.id)));
  w.close("});");
}

void emit_half_values(Gen& g, const lower::Loop& loop) {
  for (const auto& s : loop.sums) {
    g.w.line(fmt::format("const {} {} = H{}.at(i);", g.ex.value_type(s.type), g.ex.sum_local(s.id),
                         s.id));
    if (s.stored) g.w.line(fmt::format("{}[i] = {};", g.ex.sum_array(s.id), g.ex.sum_local(s.id)));
  }
}

namespace {

/// Per sum id, its pair calls in `e`.
void count_uses(const Gen& g, const ast::Expr& e, std::map<int, int>& uses) {
  if (const auto* c = std::get_if<ast::Call>(&e.node); c && c->kind == ast::CallKind::pair) {
    if (auto it = g.lp.sums.find(c); it != g.lp.sums.end()) ++uses[it->second.id];
  }
  lower::for_each_child(e, [&](const ast::Expr& k) { count_uses(g, k, uses); });
}

/// True when some pair body of the loop (summand, lets, radius) reads the symbol.
bool pair_bodies_read(const Gen& g, const lower::Loop& loop, int sym) {
  const std::set<int> one{sym};
  for (const auto& s : loop.sums) {
    const auto& in = g.p.pair_instances.at(s.instance);
    if (in.sum && lower::reads_any(g.p, *in.sum, one)) return true;
    if (in.within && lower::reads_any(g.p, *in.within, one)) return true;
    for (const auto& l : in.lets)
      if (l.value && lower::reads_any(g.p, *l.value, one)) return true;
  }
  return false;
}

}  // namespace

std::map<int, int> half_sum_fields(const Gen& g, const lower::Loop& loop) {
  if (auto it = g.sum_fields.find(&loop); it != g.sum_fields.end()) return it->second;
  std::map<int, int>& out = g.sum_fields[&loop];
  if (cell_half_splits(g, loop).empty()) return out;
  std::set<int> taken;
  for (const auto& s : loop.sums) {
    if (s.stored) continue;
    int user = -1, calls = 0;
    for (std::size_t k = 0; k < loop.body.size(); ++k) {
      std::map<int, int> uses;
      const auto& eq = *loop.body[k].eq;
      if (eq.rhs) count_uses(g, *eq.rhs, uses);
      if (eq.where) count_uses(g, *eq.where, uses);
      if (uses.count(s.id)) user = static_cast<int>(k), calls += uses[s.id];
    }
    if (user < 0 || calls != 1) continue;
    const lower::Assign& a = loop.body[user];
    if (a.kind != lower::TargetKind::field || a.buffered || a.history || a.eq->where ||
        g.ex.value_type(a.type) != g.ex.value_type(s.type) || taken.count(a.symbol) ||
        pair_bodies_read(g, loop, a.symbol))
      continue;
    bool read_first = false;  // the old value read by the equation or one before it
    const std::set<int> target{a.symbol};
    for (int k = 0; k <= user; ++k) {
      const auto& eq = *loop.body[k].eq;
      read_first = read_first || (eq.rhs && lower::reads_any(g.p, *eq.rhs, target)) ||
                   (eq.where && lower::reads_any(g.p, *eq.where, target));
    }
    if (read_first) continue;
    out[s.id] = a.symbol;
    taken.insert(a.symbol);
  }
  return out;
}

namespace {

/// The condition where a sum of a pass visiting each pair once is needed (PairSum::guard, or
/// the loop's), at i and at j; empty when it is needed everywhere (or the condition draws
/// random numbers, which only hold at i).
std::pair<std::string, std::string> half_guard(const Gen& g, const lower::Loop& loop,
                                               const lower::PairSum& s) {
  const ast::Expr* guard = s.guard ? s.guard : loop.guard;
  if (!guard) return {};
  ExprContext at_i, at_j;
  at_i.where = at_j.where = Where::particle;
  at_j.swap_sides = true;
  std::string gi = "(" + g.ex.emit(*guard, at_i) + ")", gj = "(" + g.ex.emit(*guard, at_j) + ")";
  if (gi.find("s.rand(") != std::string::npos) return {};
  return {gi, gj};
}

/// The product of a split's one-sided factors (a divisor as its reciprocal).
std::string side_factors(const Gen& g, const lower::PairSplit& split, const ExprContext& c) {
  std::string num, den;
  for (const auto& f : split.factors) {
    std::string& to = f.divides ? den : num;
    to += (to.empty() ? "" : " * ") + g.ex.emit(*f.expr, c);
  }
  if (num.empty()) num = "1.0";
  return den.empty() ? num : fmt::format("{} / ({})", num, den);
}

/// A summand with one-sided factors F: F(i, j) c to i and ±F(j, i) c to j.
void split_term(Gen& g, const lower::PairSum& s, const lower::PairSplit& split,
                const ExprContext& c, const std::string& gi, const std::string& gj,
                const std::string& comment) {
  Writer& w = g.w;
  const auto& in = instance_of(g, s);
  const char* sign = split.parity == Parity::antisymmetric ? "-" : "+";
  std::map<const ast::Expr*, std::string> ones;
  for (const auto& f : split.factors) ones[f.expr] = "1.0";
  ExprContext rest = c, swapped = c;
  rest.replace = &ones;
  swapped.swap_sides = true;
  w.line(fmt::format("const {} c{} = {};{} without its one-sided factors", g.ex.value_type(s.type),
                     s.id, g.ex.emit_as(*in.sum, s.type, rest),
                     comment.empty() ? "  //" : comment));
  w.line(fmt::format("const double a{} = {};  // the factors seen from i", s.id,
                     side_factors(g, split, c)));
  w.line(fmt::format("const double b{} = {};  // ... and from j", s.id,
                     side_factors(g, split, swapped)));
  w.line(fmt::format("{}{} += a{} * c{};", gi.empty() ? "" : "if (" + gi + ") ",
                     g.ex.sum_local(s.id), s.id, s.id));
  w.line(fmt::format("if ({}j < n) H{}[j] {}= b{} * c{};  // a ghost's own row gives it its term",
                     gj.empty() ? "" : gj + " && ", s.id, sign, s.id, s.id));
}

}  // namespace

void emit_half_term(Gen& g, const lower::Loop& loop, const lower::PairSum& s,
                    const lower::PairSplit& split, const ExprContext& c,
                    const std::string& comment) {
  Writer& w = g.w;
  const auto& in = instance_of(g, s);
  const std::string type = g.ex.value_type(s.type), t = fmt::format("t{}", s.id);
  const char* sign = split.parity == Parity::antisymmetric ? "-" : "+";
  const auto [gi, gj] = half_guard(g, loop, s);
  if (!gi.empty()) w.open(fmt::format("if ({} || {}) {{  // needed only where this holds", gi, gj));
  if (split.factors.empty()) {
    w.line(fmt::format("const {} {} = {};{}", type, t, g.ex.emit_as(*in.sum, s.type, c), comment));
    w.line(
        fmt::format("{}{} += {};", gi.empty() ? "" : "if (" + gi + ") ", g.ex.sum_local(s.id), t));
    w.line(fmt::format("if ({}j < n) H{}[j] {}= {};  // a ghost's own row gives it its term",
                       gj.empty() ? "" : gj + " && ", s.id, sign, t));
  } else {
    split_term(g, s, split, c, gi, gj, comment);
  }
  if (!gi.empty()) w.close();
}

std::vector<lower::PairSplit> cell_half_splits(const Gen& g, const lower::Loop& loop) {
  if (auto it = g.splits.find(&loop); it != g.splits.end()) return it->second;
  std::vector<lower::PairSplit>& out = g.splits[&loop];
  if (g.opt.half && loop.kind == lower::LoopKind::cells && !verlet_reach(g).empty())
    out = lower::half_cells_splits(g.p, loop);
  return out;
}

bool verlet_half(const Gen& g) {
  if (verlet_reach(g).empty()) return false;
  bool any = false;
  for (const auto& st : g.lp.stages) {
    const auto* l = std::get_if<lower::Loop>(&st);
    if (!l || l->kind != lower::LoopKind::cells) continue;
    if (cell_half_splits(g, *l).empty()) return false;
    any = true;
  }
  return any;
}

}  // namespace naut::codegen
