// Case::step: the stages of the loop IR as plain OpenMP loops (runtime/API.md "Neighbours").
#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <set>

#include "codegen/gen.hpp"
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

bool instance_uses(const ast::Program& p, const ast::PairInstance& inst, const char* name) {
  if (inst.sum && uses_name(p, *inst.sum, name)) return true;
  if (inst.within && uses_name(p, *inst.within, name)) return true;
  for (const auto& l : inst.lets)
    if (l.value && uses_name(p, *l.value, name)) return true;
  return false;
}

std::string zero_of(const Gen& g, const Type& t) {
  return t.shape == Shape::scalar ? "0.0" : g.ex.value_type(t) + "{}";
}

/// min or max over the components of the domain's cell size.
std::string cell_extreme(const Gen& g, const char* op) {
  std::string s = "s.info().domain.cell[0]";
  for (int a = 1; a < g.p.dimensions; ++a)
    s = fmt::format("nrt::{}({}, s.info().domain.cell[{}])", op, s, a);
  return s;
}

/// Emits one Loop stage.
class LoopWriter {
 public:
  LoopWriter(Gen& g, const Loop& loop, int number) : g_(g), loop_(loop), number_(number) {}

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
    w.blank();
    w.line(header());
    w.open("{");
    prologue();
    if (ring_) ring();
    if (!loop_.body.empty())
      w.line("unsigned bad = 0;  // bit k: equation k of this loop wrote a non-finite value");
    w.directive(pragma());
    w.open("for (int i = 0; i < n; ++i) {");
    if (!loop_.sums.empty()) ring_ ? ring_values() : sums();
    for (std::size_t k = 0; k < loop_.body.size(); ++k) tail(loop_.body[k], k);
    w.close();
    epilogue();
    w.close();
  }

  /// MPI: the ring pass. Every rank's block of r and one scalar visits every rank; each sum
  /// accumulates its terms per particle in a compensated sum (A<id>), so the result does not
  /// depend (to the last bit, nearly always) on the order the blocks arrive in. The own block
  /// holds i itself: `d2 > 0` stands for j != i.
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

  /// The statement adding `term` to sum `id` (MPI ring: to its compensated sum).
  std::string add_to(int id, const std::string& term) const {
    return ring_ ? fmt::format("{}.add({});", g_.ex.sum_local(id), term)
                 : fmt::format("{} += {};", g_.ex.sum_local(id), term);
  }

  const ast::PairInstance& inst(const lower::PairSum& s) const {
    return g_.p.pair_instances.at(s.instance);
  }

  /// Pair passes hand out small chunks on demand, so a thread whose core is busy with another
  /// process does not hold up the others (results cannot differ: every i writes only its own
  /// entries and `bad` is an OR); plain loops are short and memory-bound: static halves.
  std::string pragma() const {
    std::string p = loop_.kind == LoopKind::plain
                        ? "#pragma omp parallel for schedule(static)"
                        : "#pragma omp parallel for schedule(dynamic, 32)";
    if (!loop_.body.empty()) p += " reduction(| : bad)";
    return p + (loop_.kind == LoopKind::plain ? " if (n > nrt::parallel_min)"
                                              : " if (n > nrt::parallel_min_pair)");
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
      w.line("const auto& nb = s.neighbours();");
      for (int f : loop_.refresh)
        w.line(fmt::format("s.refresh({}{});", g_.ex.field_array(f),
                           g_.p.symbols[f].antisymmetric ? ", true" : ""));
    }
    w.line("const int n = s.n;");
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
    bool need_n = false, need_d = loop_.kind == LoopKind::cells;
    split_ = loop_.kind == LoopKind::all_pairs && !ring_;
    for (const auto& s : loop_.sums) {
      if (ring_)
        w.line(fmt::format("auto& {} = A{}[i];", g_.ex.sum_local(s.id), s.id));
      else
        w.line(fmt::format("{} {} = {};", g_.ex.value_type(s.type), g_.ex.sum_local(s.id),
                           zero_of(g_, s.type)));
      need_n = need_n || instance_uses(g_.p, inst(s), "n_ij");
      need_d = need_d || need_n || instance_uses(g_.p, inst(s), "d_ij");
      split_ = split_ && !inst(s).including_self;
    }
    if (loop_.kind == LoopKind::cells) {
      w.line("const int ci = nb.cell_of(i);");
      w.open("for (int o = 0; o < nb.stencil_size(); ++o) {");
      w.line("const int c = ci + nb.stencil(o);");
      w.open("for (int j = nb.cell_begin(c), e = nb.cell_end(c); j < e; ++j) {");
    } else if (ring_) {
      w.open("for (std::int64_t j = 0; j < b.count; ++j) {");
    } else if (split_) {
      // j < i, then j > i: a loop body without a branch (it vectorises).
      w.open("for (int half = 0; half < 2; ++half) {");
      w.open("for (int j = half ? i + 1 : 0, e = half ? n : i; j < e; ++j) {");
    } else {
      w.open("for (int j = 0; j < n; ++j) {");
    }
    w.line(ring_ ? "const V r_ij = b.r[j] - P.r[i];" : "const V r_ij = P.r[j] - P.r[i];");
    w.line("const double d2 = nrt::dot(r_ij, r_ij);");
    if (loop_.kind == LoopKind::cells) w.line("if (!(d2 < reach2)) continue;");
    if (need_d) w.line("const double d_ij = std::sqrt(d2);");
    if (need_n) w.line("const V n_ij = d_ij > 0.0 ? r_ij / d_ij : V{};");
    // Consecutive sums with the same condition share one test (and the compiler their
    // common subexpressions, e.g. a kernel gradient).
    for (std::size_t k = 0; k < loop_.sums.size();) {
      const std::string cond = condition(loop_.sums[k]);
      std::size_t end = k + 1;
      while (end < loop_.sums.size() && condition(loop_.sums[end]) == cond) ++end;
      if (end == k + 1) {
        sum_body(loop_.sums[k], cond);
      } else if (lets_agree(k, end)) {
        shared_body(k, end, cond);
      } else {
        w.open(cond.empty() ? "{" : "if (" + cond + ") {");
        for (std::size_t m = k; m < end; ++m) sum_body(loop_.sums[m], "");
        w.close();
      }
      k = end;
    }
    w.close();
    if (loop_.kind == LoopKind::cells || split_) w.close();
    for (const auto& s : loop_.sums)
      if (s.stored && !ring_)
        w.line(fmt::format("{}[i] = {};", g_.ex.sum_array(s.id), g_.ex.sum_local(s.id)));
  }

  /// When a pair counts: 0 < d_ij < radius (or every other particle), j == i with `including self`.
  std::string condition(const lower::PairSum& s) const {
    const auto& in = inst(s);
    std::string cond;
    if (in.within_kind == ast::WithinKind::all) {
      if (split_) return "";  // the loop skips j == i
      cond = ring_ ? "d2 > 0.0" : "j != i";
    } else if (auto it = radius_.find(s.id); it != radius_.end()) {
      cond = "d_ij > 0.0 && d_ij < " + it->second;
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

  /// One sum's lets and accumulation, under `if (cond)` (or a plain block when cond is "").
  void sum_body(const lower::PairSum& s, const std::string& cond) {
    Writer& w = g_.w;
    const auto& in = inst(s);
    ExprContext c;
    c.where = Where::pair;
    c.at_j = at_j_;
    g_.line_directive(in.sum ? in.sum->range : SourceRange{});
    const std::string name = comment_text(in.call ? in.call->callee : "pair");
    w.open(cond.empty() ? "{  // " + name : fmt::format("if ({}) {{  // {}", cond, name));
    for (const auto& l : in.lets) w.line(let_text(l));
    w.line(add_to(s.id, g_.ex.emit_as(*in.sum, s.type, c)));
    w.close();
  }

  std::string let_text(const ast::PairInstance::Let& l) const {
    ExprContext c;
    c.where = Where::pair;
    c.at_j = at_j_;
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
      for (const auto& l : inst(loop_.sums[m]).lets) {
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
               comment_text(inst(loop_.sums[m]).call ? inst(loop_.sums[m]).call->callee : "pair");
    w.open(fmt::format("{}{{  // {} (shared lets computed once)",
                       cond.empty() ? "" : "if (" + cond + ") ", names));
    std::set<std::string> done;
    ExprContext c;
    c.where = Where::pair;
    c.at_j = at_j_;
    for (std::size_t m = k; m < end; ++m) {
      const auto& s = loop_.sums[m];
      const auto& in = inst(s);
      g_.line_directive(in.sum ? in.sum->range : SourceRange{});
      for (const auto& l : in.lets)
        if (done.insert(g_.ex.let(l.symbol)).second) w.line(let_text(l));
      w.line(add_to(s.id, g_.ex.emit_as(*in.sum, s.type, c)) + "  // " +
             comment_text(in.call ? in.call->callee : "pair"));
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
      if (seen.first > 1) repeated.emplace_back(text, seen.second);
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
    w.line("bad = s.agree_bad(bad);  // MPI: every rank then makes the same (collective) checks");
    w.open("if (bad != 0u) {");
    for (std::size_t k = 0; k < loop_.body.size(); ++k) {
      const Assign& a = loop_.body[k];
      w.line(fmt::format("if ((bad & {:#x}u) != 0u && !s.finite({}, {}, {}))", 1u << k,
                         g_.ex.field_array(a.symbol), cpp_string(g_.message_label(a)),
                         cpp_string(g_.p.symbols[a.symbol].name)));
      w.line("  return nrt::Status::failed;");
    }
    w.close();
  }

  Gen& g_;
  const Loop& loop_;
  int number_;
  std::map<int, std::string> current_;  ///< buffered fields: where their new value at i is
  std::map<int, std::string> radius_;   ///< sum id -> the variable holding its radius
  bool split_ = false;  ///< all-pairs loop in two halves around j == i (no j != i test)
  bool ring_ = false;   ///< writing the MPI ring pass of an all-pairs loop
  int scalar_ = -1;     ///< the ring: the scalar field sent with r (-1: none)
  std::map<int, std::string> at_j_map_;  ///< the ring: symbol -> its array in the block
  const std::map<int, std::string>* at_j_ = nullptr;
};

void write_global(Gen& g, const lower::GlobalSet& gs) {
  const Assign& a = gs.assign;
  const ast::Equation& eq = *a.eq;
  ExprContext c;
  c.where = Where::global;
  c.user_dt = a.kind == TargetKind::dt;  // `dt = dt * 1.1` grows the user's dt, not a clipped one
  g.w.blank();
  g.line_directive(eq.range);
  g.w.open("{  // " + g.source_comment(eq.range));
  if (eq.where) g.w.open(fmt::format("if ({}) {{", g.ex.emit(*eq.where, c)));
  const std::string target = g.ex.global(a.symbol);
  g.w.line(
      fmt::format("const {} v = {};", g.ex.value_type(a.type), g.ex.emit_as(*eq.rhs, a.type, c)));
  g.w.line(fmt::format("if (!s.finite_global(v, {}, {})) return nrt::Status::failed;",
                       cpp_string(g.message_label(a)), cpp_string(g.p.symbols[a.symbol].name)));
  if (a.history) g.w.line(fmt::format("{} = {};", g.ex.history(a.symbol), target));
  g.w.line(target + " = v;");
  if (a.kind == TargetKind::dt)
    g.w.line(fmt::format("if (!s.positive_dt({})) return nrt::Status::failed;",
                         cpp_string(g.message_label(a))));
  if (eq.where) g.w.close();
  g.w.close();
}

void write_reduce(Gen& g, const lower::Reduce& r) {
  ExprContext c;
  c.where = Where::particle;
  g.w.blank();
  g.line_directive(r.call->callee_range.valid() ? r.call->callee_range : SourceRange{});
  g.w.line(fmt::format("const {} {} = s.reduce_{}(s.n, [&](int i) {{ return {}; }});",
                       g.ex.value_type(r.type), g.ex.reduction(r.id), r.op,
                       g.ex.emit(*r.call->args.at(0), c)));
}

}  // namespace

void emit_scratch(Gen& g) {
  if (!g.has_scratch()) return;
  g.w.blank();
  g.w.line("// ---- the step's scratch arrays: pair sums read after their pass, write buffers");
  g.w.open("struct Scratch {");
  std::set<int> buffers;
  for (const auto& st : g.lp.stages) {
    const auto* l = std::get_if<Loop>(&st);
    if (!l) continue;
    for (const auto& s : l->sums)
      if (s.stored) g.w.line(fmt::format("std::vector<{}> s{};", g.ex.value_type(s.type), s.id));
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
  for (const auto& st : g.lp.stages) {
    if (const auto* l = std::get_if<Loop>(&st)) {
      LoopWriter(g, *l, number++).write();
    } else if (const auto* gs = std::get_if<lower::GlobalSet>(&st)) {
      write_global(g, *gs);
    } else if (const auto* r = std::get_if<lower::Reduce>(&st)) {
      write_reduce(g, *r);
    } else {
      g.w.line(
          "s.moved();  // r was written: confine now; the cell list is rebuilt when next used");
    }
  }
  g.w.line("return nrt::Status::ok;");
  g.w.close();
}

}  // namespace naut::codegen
