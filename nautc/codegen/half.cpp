// All-pairs passes that visit each unordered pair once (Newton's third law): the sums' terms are
// proved symmetric or antisymmetric in i and j (lower/symmetry.hpp), each term goes to i and,
// with its sign, to j (nrt/half_pairs.hpp). The pass's tail equations follow in their own loop
// (step.cpp), which reads the sums from the HalfSum arrays (emit_half_values).
#include <fmt/format.h>

#include <cassert>

#include "codegen/gen.hpp"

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

std::vector<lower::PairSplit> cell_half_splits(const Gen& g, const lower::Loop& loop) {
  if (!g.opt.half || loop.kind != lower::LoopKind::cells || verlet_reach(g).empty()) return {};
  return lower::half_cells_splits(g.p, loop);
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
