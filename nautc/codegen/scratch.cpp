// The step's storage outside the particle arrays: the plan of which neighbour passes share a
// pair list, and the Scratch struct (stored sums, write buffers, pair invariants, the sums of
// passes that visit each pair once).
#include <fmt/format.h>

#include <set>

#include "codegen/gen.hpp"

namespace naut::codegen {

using lower::Loop;
using lower::LoopKind;

/// For every stage: the neighbour passes that run between two position updates share one pair
/// list when there are two or more of them (one pass alone gains nothing from a list). Without
/// fusion (the reference form, one pass per pair sum) every pass scans its own cells.
std::vector<ListUse> plan_pair_lists(const lower::LoopProgram& lp) {
  std::vector<ListUse> use(lp.stages.size(), ListUse::cells);
  if (!lp.fused) return use;
  std::vector<std::size_t> group;
  auto flush = [&] {
    if (group.size() >= 2)
      for (std::size_t k = 0; k < group.size(); ++k)
        use[group[k]] = k == 0 ? ListUse::build : ListUse::read;
    group.clear();
  };
  for (std::size_t k = 0; k < lp.stages.size(); ++k) {
    if (std::holds_alternative<lower::Rebuild>(lp.stages[k])) flush();
    const auto* l = std::get_if<Loop>(&lp.stages[k]);
    if (l && l->kind == LoopKind::cells) group.push_back(k);
  }
  flush();
  return use;
}

namespace {

bool uses_pair_list(const lower::LoopProgram& lp) {
  for (ListUse u : plan_pair_lists(lp))
    if (u != ListUse::cells) return true;
  return false;
}

}  // namespace

void emit_scratch(Gen& g) {
  if (!verlet_reach(g).empty()) {
    emit_verlet_accessor(g);
  } else if (uses_pair_list(g.lp)) {
    g.w.blank();
    g.w.line("// ---- the pair list shared by the neighbour passes between position updates");
    g.w.open("nrt::PairList& pair_list() {");
    g.w.line("static nrt::PairList L;");
    g.w.line("return L;");
    g.w.close();
  }
  if (!g.has_scratch()) return;
  g.w.blank();
  g.w.line(
      "// ---- the step's scratch arrays: pair sums read after their pass, write buffers, pair");
  g.w.line("// invariants");
  g.w.open("struct Scratch {");
  std::set<int> buffers;
  std::set<std::string> invariants;
  for (const auto& st : g.lp.stages) {
    const auto* l = std::get_if<Loop>(&st);
    if (!l) continue;
    for (const auto& v : pair_invariants(g, *l))
      if (invariants.insert(v.array).second)
        g.w.line(fmt::format("std::vector<{}> {};  // a pair invariant, e.g. {}", v.type, v.array,
                             comment_text(v.at_j)));
    for (const auto& s : l->sums)
      if (s.stored) g.w.line(fmt::format("std::vector<{}> s{};", g.ex.value_type(s.type), s.id));
    const auto in_fields = half_sum_fields(g, *l);
    if (!cell_half_splits(g, *l).empty())
      for (const auto& s : l->sums)
        if (!in_fields.count(s.id))
          g.w.line(fmt::format("std::vector<{}> h{};  // each pair once: the terms from both ends",
                               g.ex.value_type(s.type), s.id));
    for (const auto& a : l->body)
      if (a.buffered && buffers.insert(a.symbol).second)
        g.w.line(fmt::format("std::vector<{}> {};", g.ex.value_type(a.type),
                             g.ex.buffer(a.symbol).substr(2)));
  }
  g.w.close("};");
  g.w.blank();
  g.w.open("Scratch& scratch() {");
  g.w.line("static Scratch S;");
  g.w.line("return S;");
  g.w.close();
}

}  // namespace naut::codegen
