// Case::step: the stages of the loop IR as plain OpenMP loops (runtime/API.md "Neighbours").
#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <set>

#include "codegen/gen.hpp"
#include "lower/symmetry.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

using lower::Assign;
using lower::Loop;
using lower::LoopKind;
using lower::TargetKind;
using Where = ExprContext::Where;

namespace {

/// `d_ij^2`, `d_ij^4`, … (written as powers of d2 = |r_ij|^2: no square root needed).
bool even_distance_power(const ast::Expr& e) {
  const auto* b = std::get_if<ast::Binary>(&e.node);
  if (!b || b->op != ast::BinaryOp::pow || !b->lhs || !b->rhs) return false;
  const auto* base = std::get_if<ast::NameRef>(&b->lhs->node);
  const auto* k = std::get_if<ast::NumberLit>(&b->rhs->node);
  return base && base->name == "d_ij" && k && k->value > 0 && k->value <= 16 &&
         std::fmod(k->value, 2.0) == 0.0;
}

bool uses_name(const ast::Program& p, const ast::Expr& e, const char* name) {
  if (const auto* n = std::get_if<ast::NameRef>(&e.node); n && n->name == name) return true;
  if (even_distance_power(e)) return false;  // emitted from d2
  bool found = false;
  lower::for_each_child(e, [&](const ast::Expr& c) { found = found || uses_name(p, c, name); });
  return found;
}

}  // namespace

bool instance_uses(const ast::Program& p, const ast::PairInstance& inst, const char* name) {
  if (inst.sum && uses_name(p, *inst.sum, name)) return true;
  if (inst.within && uses_name(p, *inst.within, name)) return true;
  for (const auto& l : inst.lets)
    if (l.value && uses_name(p, *l.value, name)) return true;
  return false;
}

namespace {

/// True when a cells loop can test its radii on d2 = |r_ij|^2 instead of d_ij (no square root
/// per candidate): every radius is the same at every pair of the loop (a constant, param or
/// var, or the cell size) and no sum reads d_ij or n_ij. The test `d2 < sqrt_bound(R)` is then
/// exactly `d_ij < R` (nrt::sqrt_bound, nrt/rsqrt.hpp), so the terms summed do not change.
bool tests_on_d2(const ast::Program& p, const Loop& loop) {
  if (loop.kind != LoopKind::cells || loop.sums.empty()) return false;
  for (const auto& s : loop.sums) {
    const auto& in = p.pair_instances.at(s.instance);
    const bool constant = in.within_kind == ast::WithinKind::cell ||
                          (in.within_kind == ast::WithinKind::expr && in.within &&
                           in.within->type.locality < Locality::per_particle);
    if (!constant || instance_uses(p, in, "d_ij") || instance_uses(p, in, "n_ij")) return false;
  }
  return true;
}

std::string zero_of(const Gen& g, const Type& t) {
  return t.shape == Shape::scalar ? "0.0" : g.ex.value_type(t) + "{}";
}

/// Emits one Loop stage.
class LoopWriter {
 public:
  LoopWriter(Gen& g, const Loop& loop, int number, ListUse list, bool verlet)
      : g_(g), loop_(loop), number_(number), list_(list), verlet_(verlet) {}

  /// An all-pairs loop is written twice: under `#if NRT_FLAVOUR_MPI` as a ring pass over the
  /// ranks' blocks (or an #error when ring_plan says it cannot be), else as the serial loop.
  void write() {
    if (loop_.kind != LoopKind::all_pairs) return write_loop();
    const RingPlan plan = ring_plan(g_.lp, loop_);
    g_.w.blank();
    g_.w.directive("#if NRT_FLAVOUR_MPI");
    if (plan.ok) {
      ring_ = true;
      scalar_ = plan.scalar;
      write_loop();
      ring_ = false;
      g_.w.directive("#else");
    } else {
      g_.w.directive(
          "#error \"a within-all sum of this case cannot run on MPI ranks (see nautc --mpi)\"");
      g_.w.directive("#endif");
    }
    write_loop();
    if (plan.ok) g_.w.directive("#endif");
  }

 private:
  void write_loop() {
    Writer& w = g_.w;
    split_ = loop_.kind == LoopKind::all_pairs && !ring_;
    for (const auto& s : loop_.sums) split_ = split_ && !inst(s).including_self;
    half_ = split_ && g_.opt.half ? lower::half_loop_parities(g_.p, loop_)
                                  : std::vector<lower::Parity>{};
    cell_half_ = verlet_ && !ring_ ? cell_half_splits(g_, loop_) : std::vector<lower::PairSplit>{};
    half_list_ = verlet_ && verlet_half(g_);
    d2_ = tests_on_d2(g_.p, loop_);
    w.blank();
    w.line(header());
    w.open("{");
    prologue();
    if (ring_) ring();
    if (!half_.empty()) emit_half_pass(g_, loop_, half_);  // half.cpp
    if (!cell_half_.empty()) half_cells_pass();
    open_particles();
    if (!loop_.sums.empty()) values();
    for (std::size_t k = 0; k < loop_.body.size(); ++k) tail(loop_.body[k], k);
    w.close();
    if (loop_.kind != LoopKind::plain) w.close("});");
    w.close("});");
    if (list_ == ListUse::build)
      w.line("if (!L.complete()) L.build(nb, P.r.data(), n, list_reach2);  // a particle had more");
    epilogue();
    w.close();
  }

  /// The sums at i: accumulated here, or read from the arrays of the pass before the loop.
  void values() {
    if (ring_) return ring_values();
    if (!half_.empty()) return emit_half_values(g_, loop_);
    if (cell_half_.empty()) return sums();
    for (const auto& s : loop_.sums) {
      g_.w.line(fmt::format("const {} {} = H{}[i];", g_.ex.value_type(s.type),
                            g_.ex.sum_local(s.id), s.id));
      if (s.stored)
        g_.w.line(fmt::format("{}[i] = {};", g_.ex.sum_array(s.id), g_.ex.sum_local(s.id)));
    }
  }

  /// A neighbour pass visiting each pair once (nrt/half_cells.hpp): the sums' arrays H<id>,
  /// zeroed, then every i adds its terms to itself and, with their signs, to its partners j > i.
  void half_cells_pass() {
    Writer& w = g_.w;
    w.line("// each pair of particles once: the term goes to i and, by its symmetry, +term or");
    w.line("// -term to j (nrt/half_cells.hpp: blocks in a fixed order, the same on any thread");
    w.line("// count); the equations follow in a loop of their own");
    const auto in_fields = half_sum_fields(g_, loop_);
    for (std::size_t k = 0; k < loop_.sums.size(); ++k) {
      const auto& s = loop_.sums[k];
      auto it = in_fields.find(s.id);
      const std::string array =
          it != in_fields.end() ? g_.ex.field_array(it->second) : fmt::format("S.h{}", s.id);
      w.line(fmt::format(
          "nrt::zero_sums({}, n);  // {}: {}{}", array,
          comment_text(inst(s).call ? inst(s).call->callee : "pair"),
          cell_half_[k].parity == lower::Parity::antisymmetric ? "antisymmetric" : "symmetric",
          it != in_fields.end() ? " (its equation then overwrites it)" : ""));
      w.line(fmt::format("{}* const H{} = {}.data();", g_.ex.value_type(s.type), s.id, array));
    }
    w.open("nrt::half_cells(L, n, [&](const int i) {");
    std::vector<const lower::PairSum*> all;
    for (const auto& s : loop_.sums) {
      all.push_back(&s);
      w.line(fmt::format("{} {} = {};", g_.ex.value_type(s.type), g_.ex.sum_local(s.id),
                         zero_of(g_, s.type)));
    }
    candidates(all);
    for (const auto& s : loop_.sums)
      w.line(fmt::format("H{}[i] += {};", s.id, g_.ex.sum_local(s.id)));
    w.close("});");
  }

  /// MPI: the ring pass. Every rank's block of r and one scalar visits every rank; each sum
  /// accumulates its terms per particle in a compensated sum (A<id>), so the result does not
  /// depend (to the last bit, nearly always) on the order the blocks arrive in. The own block
  /// (`b.own`) holds i itself at index i: j != i is tested there only, so a particle at the same
  /// position as i on another rank counts as it does serially.
  void ring() {
    Writer& w = g_.w;
    const int d = g_.p.dimensions;
    for (const auto& sm : loop_.sums)
      w.line(fmt::format("std::vector<nrt::mpi::Compensated<{}>> A{}(n);",
                         g_.ex.value_type(sm.type), sm.id));
    w.line("std::vector<double> mj(n);  // the scalar read at j, sent with r");
    if (scalar_ >= 0)
      w.line(fmt::format("for (int i = 0; i < n; ++i) mj[i] = {}[i];", g_.ex.field_array(scalar_)));
    at_j_map_.clear();
    at_j_map_[g_.lp.r_symbol] = "b.r";
    if (scalar_ >= 0) at_j_map_[scalar_] = "b.m";
    at_j_ = &at_j_map_;
    w.open(
        fmt::format("nrt::mpi::ring_pass<{}>(s.comm(), P.r.data(), mj.data(), n, [&](const "
                    "nrt::mpi::Block<{}>& b) {{",
                    d, d));
    w.directive("#pragma omp parallel for schedule(dynamic, 32) if (n > nrt::parallel_min_pair)");
    w.open("for (int i = 0; i < n; ++i) {");
    sums();
    w.close();
    w.close("});");
    at_j_ = nullptr;
  }

  /// MPI: each sum's value at i after the ring pass.
  void ring_values() {
    for (const auto& sm : loop_.sums) {
      g_.w.line(fmt::format("const {} {} = A{}[i].value();", g_.ex.value_type(sm.type),
                            g_.ex.sum_local(sm.id), sm.id));
      if (sm.stored)
        g_.w.line(fmt::format("{}[i] = {};", g_.ex.sum_array(sm.id), g_.ex.sum_local(sm.id)));
    }
  }

  const ast::PairInstance& inst(const lower::PairSum& s) const {
    return g_.p.pair_instances.at(s.instance);
  }

  /// Opens the loop over i inside nrt::parallel_or (a team only when the loop is long enough
  /// and threads are available; no OpenMP call at all otherwise): static blocks for plain loops
  /// (short, memory-bound), nrt::Chunks for pair passes (own block first, then help:
  /// nrt/parallel.hpp). Results cannot differ: every i writes only its own entries and the
  /// flags (`bad`, per thread) are ORed into `failed`.
  void open_particles() {
    Writer& w = g_.w;
    const bool plain = loop_.kind == LoopKind::plain;
    if (!plain)
      w.line("nrt::Chunks chunks(n);  // own static block first, then what is left of the others'");
    const std::string cond = plain                           ? "n > nrt::parallel_min"
                             : loop_.kind == LoopKind::cells ? "n > nrt::parallel_min_cells"
                                                             : "n > nrt::parallel_min_pair";
    if (loop_.body.empty()) {
      w.open("nrt::parallel_run(" + cond + ", [&] {");
    } else {
      w.line(
          "// bit k of `bad` (each thread's own): equation k of this loop wrote a non-finite "
          "value");
      w.open("unsigned failed = nrt::parallel_or(" + cond + ", [&](unsigned& bad) {");
    }
    if (plain) {
      w.directive("#pragma omp for schedule(static) nowait");
      return w.open("for (int i = 0; i < n; ++i) {");
    }
    w.open("chunks.run([&](const int i_begin, const int i_end) {");
    w.open("for (int i = i_begin; i < i_end; ++i) {");
  }

  std::string header() const {
    std::string lines;
    for (const auto& a : loop_.body) lines += (lines.empty() ? "" : ", ") + a.label;
    const char* kind = loop_.kind == LoopKind::plain   ? "particles"
                       : loop_.kind == LoopKind::cells ? "neighbour pass"
                                                       : "all-pairs pass";
    std::string h = fmt::format("// ---- loop {} ({}", number_, kind);
    if (!loop_.sums.empty())
      h += fmt::format(", {} pair sum{}", loop_.sums.size(), loop_.sums.size() > 1 ? "s" : "");
    if (!half_.empty() || !cell_half_.empty()) h += ", each pair once";
    if (!lines.empty())
      h += "): " + comment_text(lines);
    else
      h += ")";
    return h;
  }

  void prologue() {
    Writer& w = g_.w;
    bool stores = false;
    for (const auto& s : loop_.sums) stores = stores || s.stored;
    if (loop_.kind == LoopKind::all_pairs && stores && g_.lp.has_pairs)
      w.line("s.neighbours();  // sort now: a later pass must not reorder the stored sums");
    if (loop_.kind == LoopKind::cells) {
      emit_step_radius_checks(g_, loop_);
      if (verlet_)
        w.line(half_list_ ? "const auto& L = VL.prepare(s, P.r, P.nrt_list_r, reach_max, false, "
                            "true);  // kept or rebuilt, only j > i"
               : verlet_self(g_)
                   ? "const auto& L = VL.prepare(s, P.r, P.nrt_list_r, reach_max);  // kept or "
                     "rebuilt"
                   : "const auto& L = VL.prepare(s, P.r, P.nrt_list_r, reach_max, false);  // kept "
                     "or rebuilt, without j == i");
      w.line("const auto& nb = s.neighbours();");
      for (int f : loop_.refresh)
        w.line(fmt::format("s.refresh({}{});", g_.ex.field_array(f),
                           g_.p.symbols[f].antisymmetric ? ", true" : ""));
      invariants_ = emit_pair_invariants(g_, pair_invariants(g_, loop_));
    }
    w.line("const int n = s.n;");
    if (list_ != ListUse::cells && !verlet_) w.line("auto& L = pair_list();");
    if (list_ == ListUse::build) {
      w.line("// this pass records the candidates within the largest cell width for the passes");
      w.line("// up to the next position update (same terms, same order as scanning the cells)");
      w.line(fmt::format("const double list_reach = {};", cell_extreme(g_, "max")));
      w.line("const double list_reach2 = list_reach * list_reach;");
      w.line("L.start(n);");
    }
    if (split_)
      w.line(fmt::format("const nrt::SoaPositions<{}> X(P.r.data(), n);  // unit-stride loads",
                         g_.p.dimensions));
    for (const auto& s : loop_.sums)
      if (s.stored) w.line(fmt::format("{}.resize(n);", g_.ex.sum_array(s.id)));
    for (const auto& a : loop_.body)
      if (a.buffered)
        w.line(fmt::format("{}.resize({}.size());", g_.ex.buffer(a.symbol),
                           g_.ex.field_array(a.symbol)));
    if (!loop_.sums.empty()) radii();
  }

  /// Radii that do not depend on the pair are computed once, before the loop.
  void radii() {
    Writer& w = g_.w;
    bool need_cell = false, pair_dependent = false;
    std::vector<std::string> global;
    std::map<std::string, std::string> named;  // radius expression -> its variable
    for (const auto& s : loop_.sums) {
      const auto& in = inst(s);
      if (in.within_kind == ast::WithinKind::cell) {
        need_cell = true;
        radius_[s.id] = "cell_r";
      } else if (in.within_kind == ast::WithinKind::expr && in.within &&
                 in.within->type.locality < Locality::per_particle) {
        const std::string text = g_.ex.emit(*in.within, ExprContext{});
        auto [it, fresh] = named.emplace(text, ExprEmitter::numbered("R", s.id));
        if (fresh) w.line(fmt::format("const double {} = {};", it->second, text));
        radius_[s.id] = it->second;
      } else {
        pair_dependent = true;  // per-pair radius or within all: no common bound
        continue;
      }
      if (std::find(global.begin(), global.end(), radius_[s.id]) == global.end())
        global.push_back(radius_[s.id]);
    }
    if (need_cell) w.line("const double cell_r = " + cell_extreme(g_, "min") + ";");
    if (d2_) {
      w.line("// d_ij < R exactly when d2 < sqrt_bound(R): the radii are tested without a root");
      std::set<std::string> bounded;
      for (const auto& entry : radius_)
        if (bounded.insert(entry.second).second)
          w.line(fmt::format("const double {0}_d2 = nrt::sqrt_bound({0});", entry.second));
    }
    if (loop_.kind != LoopKind::cells) return;
    std::string reach = pair_dependent || global.empty() ? cell_extreme(g_, "max") : global[0];
    if (!pair_dependent)
      for (std::size_t k = 1; k < global.size(); ++k)
        reach = fmt::format("nrt::max({}, {})", reach, global[k]);
    w.line("const double reach = " + reach + ";");
    w.line("const double reach2 = reach * reach;");
  }

  void sums() {
    Writer& w = g_.w;
    for (const auto& s : loop_.sums) {
      if (ring_)
        w.line(fmt::format("auto& {} = A{}[i];", g_.ex.sum_local(s.id), s.id));
      else if (split_)
        w.line(fmt::format("alignas(64) nrt::Lanes<{}> {}_l = {{}};", g_.ex.value_type(s.type),
                           g_.ex.sum_local(s.id)));
      else
        w.line(fmt::format("{} {} = {};", g_.ex.value_type(s.type), g_.ex.sum_local(s.id),
                           zero_of(g_, s.type)));
    }
    std::vector<const lower::PairSum*> all, everywhere;
    for (const auto& s : loop_.sums) all.push_back(&s);
    const std::string guard = guard_text();
    const std::string some = guard.empty() ? sum_guard_text(everywhere) : "";
    if (!guard.empty()) {
      w.open(fmt::format("if ({}) {{  // the sums are used only where this holds", guard));
      candidates(all);
      w.close();
    } else if (!some.empty()) {
      w.open(fmt::format("if ({}) {{  // every sum of the pass", some));
      candidates(all);
      w.close();
      w.open("else {  // elsewhere only the sums used there");
      candidates(everywhere);
      w.close();
    } else {
      candidates(all);
    }
    for (const auto& s : loop_.sums)
      if (s.stored && !ring_)
        w.line(fmt::format("{}[i] = {};", g_.ex.sum_array(s.id), g_.ex.sum_local(s.id)));
  }

  /// When the pass has sums needed only where one condition holds (PairSum::guard, the same
  /// text for all of them) and others needed everywhere, the condition; `everywhere` gets the
  /// others. "" when there is no such split (or in lanes or the MPI ring).
  std::string sum_guard_text(std::vector<const lower::PairSum*>& everywhere) const {
    if (ring_ || split_) return "";
    ExprContext c;
    c.where = Where::particle;
    std::string text;
    for (const auto& s : loop_.sums) {
      if (!s.guard) {
        everywhere.push_back(&s);
        continue;
      }
      const std::string t = g_.ex.emit(*s.guard, c);
      if (!text.empty() && t != text) return "";
      text = t;
    }
    return text;  // "" when no sum has a guard
  }

  /// The loop over the candidates j of i accumulating the sums `active` (and recording the
  /// pair list when this pass builds it).
  void candidates(const std::vector<const lower::PairSum*>& active) {
    Writer& w = g_.w;
    bool need_n = false, need_d = loop_.kind == LoopKind::cells && !d2_;
    for (const auto* s : active) {
      need_n = need_n || instance_uses(g_.p, inst(*s), "n_ij");
      need_d = need_d || need_n || instance_uses(g_.p, inst(*s), "d_ij");
    }
    lane_q_ = split_ && uses_lane_rsqrt(active);
    if (ring_) {
      w.open("for (std::int64_t j = 0; j < b.count; ++j) {");
    } else {
      open_candidates();
    }
    w.line(ring_    ? "const V r_ij = b.r[j] - P.r[i];"
           : split_ ? "const V r_ij = X.at(j) - r_i;"
                    : "const V r_ij = P.r[j] - P.r[i];");
    w.line("const double d2 = nrt::dot(r_ij, r_ij);");
    if (list_ == ListUse::build) {
      w.line("list_i[kept < list_last ? kept : list_last] = j;  // kept only if within list_reach");
      w.line("kept += d2 < list_reach2 ? 1 : 0;");
    }
    if (loop_.kind == LoopKind::cells && !active.empty()) w.line("if (!(d2 < reach2)) continue;");
    if (need_d && !active.empty()) w.line("const double d_ij = std::sqrt(d2);");
    if (need_n) w.line("const V n_ij = d_ij > 0.0 ? r_ij / d_ij : V{};");
    active_ = &active;
    // Consecutive sums with the same condition share one test (and the compiler their
    // common subexpressions, e.g. a kernel gradient).
    for (std::size_t k = 0; k < active.size();) {
      const std::string cond = condition(*active[k]);
      std::size_t end = k + 1;
      while (end < active.size() && condition(*active[end]) == cond) ++end;
      if (end == k + 1) {
        sum_body(*active[k], cond);
      } else if (lets_agree(k, end)) {
        shared_body(k, end, cond);
      } else {
        w.open(cond.empty() ? "{" : "if (" + cond + ") {");
        for (std::size_t m = k; m < end; ++m) sum_body(*active[m], "");
        w.close();
      }
      k = end;
    }
    active_ = nullptr;
    if (ring_)
      w.close();
    else
      close_candidates();
  }

  /// The condition under which the neighbour loop runs at i (Loop::guard), or "" (always): not
  /// when this pass records the pair list for later passes, nor in lanes or the MPI ring.
  std::string guard_text() const {
    if (!loop_.guard || ring_ || split_ || list_ == ListUse::build) return "";
    ExprContext c;
    c.where = Where::particle;
    return g_.ex.emit(*loop_.guard, c);
  }

  /// Opens the loop over the candidates j of i: the pair list, the 3^D cells (recording the
  /// list when this pass builds it), every other particle in lanes, or every particle.
  void open_candidates() {
    Writer& w = g_.w;
    if (loop_.kind == LoopKind::cells && list_ == ListUse::read) {
      w.open("for (int k = L.begin(i), e = L.end(i); k < e; ++k) {");
      w.line("const int j = L.at(k);");
      if (!cell_half_.empty() && !half_list_)
        w.line(
            "if (j <= i) continue;  // each pair once: the list also holds j < i for other passes");
    } else if (loop_.kind == LoopKind::cells) {
      if (list_ == ListUse::build) {
        w.line("int* const list_i = L.slots_of(i);");
        w.line("const int list_last = L.slots() - 1;");
        w.line("int kept = 0;");
      }
      w.line("const int ci = nb.cell_of(i);");
      w.open("for (int o = 0; o < nb.stencil_size(); ++o) {");
      w.line("const int c = ci + nb.stencil(o);");
      w.open("for (int j = nb.cell_begin(c), e = nb.cell_end(c); j < e; ++j) {");
    } else if (split_) {
      // Every j != i, in blocks of lanes: a branch-free body that vectorises, with a summation
      // order that depends on i and n only (nrt/pairs.hpp).
      w.line("const V r_i = P.r[i];");
      w.open(lane_q_ ? "nrt::for_each_other(i, n, [&](const int j, const int l, auto& Q) {"
                     : "nrt::for_each_other(i, n, [&](const int j, const int l) {");
    } else {
      w.open("for (int j = 0; j < n; ++j) {");
    }
  }

  /// Closes what open_candidates opened (lane totals, the recorded list's count).
  void close_candidates() {
    Writer& w = g_.w;
    if (split_) {
      w.close("});");
      for (const auto& s : loop_.sums)
        w.line(fmt::format("const {0} {1} = nrt::lane_total<{0}>({1}_l);", g_.ex.value_type(s.type),
                           g_.ex.sum_local(s.id)));
    } else {
      w.close();
      if (loop_.kind == LoopKind::cells && list_ == ListUse::cells) w.close();
      if (list_ == ListUse::build) {
        w.close();
        w.line("L.set_count(i, kept);");
      }
    }
  }

  /// When a pair counts: 0 < d_ij < radius (or every other particle), j == i with `including self`.
  std::string condition(const lower::PairSum& s) const {
    const auto& in = inst(s);
    std::string cond;
    if (in.within_kind == ast::WithinKind::all) {
      if (split_) return "";  // the loop skips j == i
      cond = ring_ ? "!b.own || j != i" : "j != i";
    } else if (auto it = radius_.find(s.id); it != radius_.end()) {
      cond = d2_ ? "d2 > 0.0 && d2 < " + it->second + "_d2" : "d_ij > 0.0 && d_ij < " + it->second;
    } else {
      ExprContext c;
      c.where = Where::pair;
      c.at_j = at_j_;
      cond = "d_ij > 0.0 && d_ij < " + g_.ex.emit(*in.within, c);
    }
    if (in.including_self)
      cond = in.within_kind == ast::WithinKind::all ? "true" : "j == i || (" + cond + ")";
    return cond;
  }

  /// True when the lets or terms of `active` compute x^-(k+½) in lanes (Q.qpow): then the pair
  /// callable takes the Q of nrt::for_each_other and adds through it.
  bool uses_lane_rsqrt(const std::vector<const lower::PairSum*>& active) const {
    ExprContext c;
    c.where = Where::pair;
    c.at_j = at_j_;
    c.lane_rsqrt = true;
    for (const auto* s : active) {
      const auto& in = inst(*s);
      std::string text = in.sum ? g_.ex.emit_as(*in.sum, s->type, c) : "";
      for (const auto& l : in.lets) text += let_text(l);
      if (text.find("Q.qpow(") != std::string::npos) return true;
    }
    return false;
  }

  /// One sum's lets and accumulation, under `if (cond)` (or a plain block when cond is "").
  void sum_body(const lower::PairSum& s, const std::string& cond) {
    Writer& w = g_.w;
    const auto& in = inst(s);
    const ExprContext c = pair_context();
    g_.line_directive(in.sum ? in.sum->range : SourceRange{});
    const std::string name = comment_text(in.call ? in.call->callee : "pair");
    w.open(cond.empty() ? "{  // " + name : fmt::format("if ({}) {{  // {}", cond, name));
    for (const auto& l : in.lets) w.line(let_text(l));
    add_term(s, c, "");
    w.close();
  }

  /// The statement(s) adding one pair's term to its sum: `s0 += term;`, or in a pass that
  /// visits each pair once, the term named, added to i and (signed) to a real j; a summand with
  /// one-sided factors F is written as F(i, j) c to i and ±F(j, i) c to j (lower::PairSplit).
  void add_term(const lower::PairSum& s, const ExprContext& c, const std::string& comment) {
    Writer& w = g_.w;
    const auto& in = inst(s);
    if (cell_half_.empty())
      return w.line(accumulate(s, g_.ex.emit_as(*in.sum, s.type, c)) + ";" + comment);
    std::size_t k = 0;
    while (k < loop_.sums.size() && loop_.sums[k].id != s.id) ++k;
    assert(k < cell_half_.size() && "internal compiler error: a sum without its split");
    emit_half_term(g_, loop_, s, cell_half_[k], c, comment);  // half.cpp
  }

  /// `s0 += term`, in a lane-split all-pairs pass `nrt::lane_add(s0_l, l, term)`, in the MPI
  /// ring pass `s0.add(term)` (its compensated sum).
  std::string accumulate(const lower::PairSum& s, const std::string& term) const {
    if (ring_) return fmt::format("{}.add({})", g_.ex.sum_local(s.id), term);
    if (split_ && lane_q_) return fmt::format("Q.add({}_l, {})", g_.ex.sum_local(s.id), term);
    if (split_) return fmt::format("nrt::lane_add({}_l, l, {})", g_.ex.sum_local(s.id), term);
    return fmt::format("{} += {}", g_.ex.sum_local(s.id), term);
  }

  /// Where a pair body is emitted: lanes in a split all-pairs pass, the ring's block arrays at j,
  /// this pass's pair invariants (emit_pair_invariants) in place of their terms.
  ExprContext pair_context() const {
    ExprContext c;
    c.where = Where::pair;
    c.at_j = at_j_;
    c.lane_rsqrt = split_;
    if (!invariants_.names.empty()) c.cse = &invariants_;
    return c;
  }

  std::string let_text(const ast::PairInstance::Let& l) const {
    const ExprContext c = pair_context();
    const ast::Symbol& sym = g_.p.symbols.at(l.symbol);
    return fmt::format("const {} {} = {};", g_.ex.value_type(sym.type), g_.ex.let(l.symbol),
                       g_.ex.emit_as(*l.value, sym.type, c));
  }

  /// True when the sums [k, end) never give one let name two different definitions: then they
  /// can share one block in which each let is computed once (the DEM force and torque pairs
  /// both need the overlap, stiffness, normal force and contact velocity of the same pair).
  bool lets_agree(std::size_t k, std::size_t end) const {
    std::map<std::string, std::string> seen;  // let name -> its definition
    for (std::size_t m = k; m < end; ++m)
      for (const auto& l : inst(*(*active_)[m]).lets) {
        auto [it, fresh] = seen.emplace(g_.ex.let(l.symbol), let_text(l));
        if (!fresh && it->second != let_text(l)) return false;
      }
    return true;
  }

  /// The sums [k, end) under one `if (cond)`, every distinct let once, in first-use order.
  void shared_body(std::size_t k, std::size_t end, const std::string& cond) {
    Writer& w = g_.w;
    std::string names;
    for (std::size_t m = k; m < end; ++m)
      names += (m > k ? ", " : "") +
               comment_text(inst(*(*active_)[m]).call ? inst(*(*active_)[m]).call->callee : "pair");
    w.open(fmt::format("{}{{  // {} (shared lets computed once)",
                       cond.empty() ? "" : "if (" + cond + ") ", names));
    std::set<std::string> done;
    const ExprContext c = pair_context();
    for (std::size_t m = k; m < end; ++m) {
      const auto& s = *(*active_)[m];
      const auto& in = inst(s);
      g_.line_directive(in.sum ? in.sum->range : SourceRange{});
      for (const auto& l : in.lets)
        if (done.insert(g_.ex.let(l.symbol)).second) w.line(let_text(l));
      add_term(s, c, "  // " + comment_text(in.call ? in.call->callee : "pair"));
    }
    w.close();
  }

  std::string target_array(const Assign& a) const {
    return a.buffered ? g_.ex.buffer(a.symbol) : g_.ex.field_array(a.symbol);
  }

  /// Writes `const T eK = …;` for every subexpression of `rhs` that occurs more than once
  /// (shortest first, so a longer one uses the shorter ones) and fills `cse.names`.
  void common_subexpressions(const ast::Expr& rhs, const Type& type, ExprContext c, Cse& cse) {
    cse.counting = true;
    c.cse = &cse;
    (void)g_.ex.emit_as(rhs, type, c);
    cse.counting = false;
    std::vector<std::pair<std::string, const ast::Expr*>> repeated;
    for (const auto& [text, seen] : cse.seen)
      if (seen.first > 1 && cse.unconditional.count(text)) repeated.emplace_back(text, seen.second);
    std::stable_sort(repeated.begin(), repeated.end(),
                     [](const auto& x, const auto& y) { return x.first.size() < y.first.size(); });
    for (const auto& [text, e] : repeated) {
      const std::string name = ExprEmitter::numbered("e", static_cast<int>(cse.names.size()));
      g_.w.line(fmt::format("const {} {} = {};", g_.ex.value_type(e->type), name,
                            g_.ex.emit_definition(*e, c)));
      cse.names.emplace(text, name);
    }
  }

  void tail(const Assign& a, std::size_t k) {
    Writer& w = g_.w;
    ExprContext c;
    c.where = Where::particle;
    c.current = &current_;
    const ast::Equation& eq = *a.eq;
    g_.line_directive(eq.range);
    w.open("{  // " + g_.source_comment(eq.range));
    const std::string old = g_.ex.at_i(a.symbol, c);
    const std::string target = target_array(a) + "[i]";
    if (a.buffered && eq.where) w.line(fmt::format("{} = {};", target, old));
    if (eq.where) w.open(fmt::format("if ({}) {{", g_.ex.emit(*eq.where, c)));
    Cse cse;
    common_subexpressions(*eq.rhs, a.type, c, cse);
    c.cse = &cse;
    w.line(fmt::format("const {} v = {};", g_.ex.value_type(a.type),
                       g_.ex.emit_as(*eq.rhs, a.type, c)));
    c.cse = nullptr;
    w.line(fmt::format("bad |= nrt::is_finite(v) ? 0u : {:#x}u;", 1u << k));
    if (a.history) w.line(fmt::format("{}[i] = {};", g_.ex.history(a.symbol), old));
    w.line(target + " = v;");
    if (eq.where) w.close();
    w.close();
    if (a.buffered) current_[a.symbol] = target;
  }

  void epilogue() {
    Writer& w = g_.w;
    std::set<int> swapped;
    for (const auto& a : loop_.body)
      if (a.buffered && swapped.insert(a.symbol).second)
        w.line(fmt::format("{}.swap({});", g_.ex.field_array(a.symbol), g_.ex.buffer(a.symbol)));
    if (loop_.body.empty()) return;
    w.line(
        "failed = s.agree_bad(failed);  // MPI: every rank then makes the same (collective) "
        "checks");
    w.open("if (failed != 0u) {");
    for (std::size_t k = 0; k < loop_.body.size(); ++k) {
      const Assign& a = loop_.body[k];
      w.line(fmt::format("if ((failed & {:#x}u) != 0u && !s.finite({}, {}, {}))", 1u << k,
                         g_.ex.field_array(a.symbol), cpp_string(g_.message_label(a)),
                         cpp_string(g_.p.symbols[a.symbol].name)));
      w.line("  return nrt::Status::failed;");
    }
    w.close();
  }

  Gen& g_;
  const Loop& loop_;
  int number_;
  ListUse list_;
  bool verlet_;  ///< the list is the step's Verlet list (VL), prepared before the pass
  std::map<int, std::string> current_;  ///< buffered fields: where their new value at i is
  std::map<int, std::string> radius_;   ///< sum id -> the variable holding its radius
  bool split_ = false;   ///< all-pairs loop in two halves around j == i (no j != i test)
  bool d2_ = false;      ///< the radii are tested on d2 (tests_on_d2)
  bool lane_q_ = false;  ///< the split loop's pair body calls Q.qpow (nrt/rsqrt.hpp)
  bool ring_ = false;    ///< writing the MPI ring pass of an all-pairs loop
  std::vector<lower::Parity> half_;          ///< each pair once (half.cpp): the sums' parities
  std::vector<lower::PairSplit> cell_half_;  ///< a neighbour pass, each pair once: the splits
  bool half_list_ = false;                   ///< the Verlet list holds only j > i (verlet_half)
  int scalar_ = -1;                          ///< the ring: the scalar field sent with r (-1: none)
  std::map<int, std::string> at_j_map_;      ///< the ring: symbol -> its array in the block
  const std::map<int, std::string>* at_j_ = nullptr;
  const std::vector<const lower::PairSum*>* active_ = nullptr;  ///< candidates(): its sums
  mutable Cse invariants_;  ///< this pass's pair invariants: term text -> `T<k>[j]` / `T<k>[i]`
};

}  // namespace

void emit_step(Gen& g) {
  g.w.blank();
  g.w.line("// One time step: the equations in source order.");
  g.w.open("nrt::Status Case::step(nrt::CaseState<Case>& s) {");
  g.w.line("auto& P = s.p;");
  g.w.line("auto& G = s.g;");
  g.w.line("(void)P;");
  g.w.line("(void)G;");
  if (g.has_scratch()) g.w.line("Scratch& S = scratch();");
  int number = 0;
  std::vector<ListUse> lists = plan_pair_lists(g.lp);
  const std::string reach_max = verlet_reach(g);
  const bool verlet = !reach_max.empty();
  if (verlet) {
    g.w.line("auto& VL = verlet();");
    g.w.line("// the largest interaction radius; the skin is the smallest cell width minus it");
    g.w.line("const double reach_max = " + reach_max + ";");
    for (std::size_t k = 0; k < lists.size(); ++k) {
      const auto* l = std::get_if<Loop>(&g.lp.stages[k]);
      if (l && l->kind == LoopKind::cells) lists[k] = ListUse::read;
    }
  }
  for (std::size_t k = 0; k < g.lp.stages.size(); ++k) {
    const auto& st = g.lp.stages[k];
    if (const auto* l = std::get_if<Loop>(&st)) {
      LoopWriter(g, *l, number++, lists[k], verlet).write();
    } else if (const auto* gs = std::get_if<lower::GlobalSet>(&st)) {
      write_global(g, *gs);
    } else if (const auto* r = std::get_if<lower::Reduce>(&st)) {
      write_reduce(g, *r);
    } else {
      g.w.line(
          "s.moved();  // r was written: confine now; the cell list is rebuilt when next used");
      if (verlet)
        g.w.line("VL.moved(s, P.r, P.nrt_list_r, reach_max);  // ... unless all are within skin/2");
    }
  }
  g.w.line("return nrt::Status::ok;");
  g.w.close();
}

}  // namespace naut::codegen
