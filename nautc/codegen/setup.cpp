// Case::create (particle sets, initial fields, history copies, radius checks) and
// Case::output_interval.
#include <fmt/format.h>

#include <set>

#include "codegen/gen.hpp"
#include "lower/walk.hpp"

namespace naut::codegen {

using ast::SymbolKind;

namespace {

const ast::Expr* named_arg(const ast::ParticlesDecl& d, const char* name) {
  for (const auto& a : d.args)
    if (a.name.name == name) return a.value.get();
  return nullptr;
}

ExprContext particle_ctx() {
  ExprContext c;
  c.where = ExprContext::Where::particle;
  c.inline_reductions = true;
  c.user_dt = true;
  return c;
}

/// One `particles` set → `const nrt::Range setK = s.add_…(…);`
void emit_set(Gen& g, const ast::ParticlesDecl& d, int k) {
  ExprContext gc;
  gc.user_dt = true;
  std::string gid = d.gid ? g.ex.integer(*d.gid, "std::int32_t", gc)
                          : std::to_string(d.source == ast::SetSource::snapshot ? -1 : k);
  const Type vec = Type::vector(g.p.dimensions);
  g.line_directive(d.name.range);
  std::string call;
  if (d.source == ast::SetSource::lattice) {
    auto arg = [&](const char* n) {
      const ast::Expr* e = named_arg(d, n);
      return e ? g.ex.emit_as(*e, vec, gc) : std::string("V{}");
    };
    call = fmt::format("s.add_lattice({}, {}, {}, {})", arg("origin"), arg("size"), arg("spacing"),
                       gid);
  } else {
    call = fmt::format("s.{}({}, {})",
                       d.source == ast::SetSource::file ? "add_points" : "add_snapshot",
                       cpp_string(d.path), gid);
  }
  g.w.line(fmt::format("const nrt::Range set{} = {};  // {}", k, call, comment_text(d.name.name)));
}

void emit_field_init(Gen& g, int s, const std::vector<int>& snapshot_sets) {
  const ast::Symbol& sym = g.p.symbols[s];
  g.w.open("{");
  for (int k : snapshot_sets)
    g.w.line(fmt::format("const bool from{0} = set{0}.loaded({1});", k, cpp_string(sym.name)));
  g.line_directive(sym.decl);
  g.w.directive("#pragma omp parallel for schedule(static) if (s.n > nrt::parallel_min)");
  g.w.open("for (int i = 0; i < s.n; ++i) {");
  for (int k : snapshot_sets)
    g.w.line(fmt::format("if (from{0} && set{0}.contains(i)) continue;", k));
  const std::string value = sym.init ? g.ex.emit_as(*sym.init, sym.type, particle_ctx())
                                     : g.ex.value_type(sym.type) + "{}";
  g.w.line(fmt::format("{}[i] = {};", g.ex.field_array(s), value));
  g.w.close();
  g.w.close();
}

/// The largest value of a pair radius that is not a compile-time constant, as C++ (per-particle
/// radii: the largest of a particle with itself, R[i] + R[j] at j = i).
std::string largest_radius(Gen& g, const ast::Expr& within) {
  const std::string radius = g.ex.emit(within, particle_ctx());
  if (within.type.locality < Locality::per_particle) return radius;
  return fmt::format("s.reduce_max(s.n, [&](int i) {{ const int j = i; (void)j; return {}; }})",
                     radius);
}

std::string pair_name(const ast::PairInstance& inst) {
  return inst.call ? inst.call->callee : std::string("pair");
}

/// The smallest cell width, as a statement defining `cell`.
void emit_smallest_cell(Gen& g) {
  g.w.line("double cell = s.info().domain.cell[0];");
  g.w.line(
      fmt::format("for (int a = 1; a < {}; ++a) cell = nrt::min(cell, s.info().domain.cell[a]);",
                  g.p.dimensions));
}

/// A pair radius that is not a compile-time constant must not exceed the cell size.
void emit_radius_checks(Gen& g) {
  for (const auto& inst : g.p.pair_instances) {
    if (inst.within_kind != ast::WithinKind::expr || !inst.within) continue;
    if (inst.within->type.locality == Locality::constant) continue;
    g.w.open("{");
    g.w.line("const double radius = " + largest_radius(g, *inst.within) + ";");
    emit_smallest_cell(g);
    g.w.line(fmt::format(
        "if (radius > cell) s.setup_error(std::string({}) + \": interaction radius \" + "
        "std::to_string(radius) + \" exceeds the cell size \" + std::to_string(cell));",
        cpp_string(pair_name(inst))));
    g.w.close();
  }
}

}  // namespace

void emit_step_radius_checks(Gen& g, const lower::Loop& loop) {
  if (!g.p.step) return;
  std::set<int> written;
  for (const auto& eq : g.p.step->equations)
    if (const int s = g.p.find(eq.lhs.name); s >= 0) written.insert(s);
  std::set<int> seen;  // one check per pair instance
  for (const auto& sum : loop.sums) {
    const auto& inst = g.p.pair_instances.at(sum.instance);
    if (inst.within_kind != ast::WithinKind::expr || !inst.within) continue;
    if (inst.within->type.locality <= Locality::param) continue;
    if (!lower::reads_any(g.p, *inst.within, written) || !seen.insert(sum.instance).second)
      continue;
    g.w.open("{  // " + comment_text(pair_name(inst)) +
             "'s radius changes during the run: a pair beyond one cell would be missed");
    g.w.line("const double radius = " + largest_radius(g, *inst.within) + ";");
    emit_smallest_cell(g);
    g.w.line(fmt::format("if (!(radius <= cell)) return s.radius_exceeded({}, radius, cell);",
                         cpp_string(pair_name(inst))));
    g.w.close();
  }
}

void emit_create(Gen& g) {
  g.w.blank();
  g.w.line("// Particle sets in order, then every field's initial value (declaration order).");
  g.w.open("void Case::create(nrt::CaseState<Case>& s) {");
  g.w.line("auto& P = s.p;");
  g.w.line("auto& G = s.g;");
  g.w.line("(void)P;");
  g.w.line("(void)G;");
  std::vector<int> snapshot_sets;
  for (std::size_t k = 0; k < g.p.particle_sets.size(); ++k) {
    const auto* d = g.p.particle_sets[k];
    emit_set(g, *d, static_cast<int>(k));
    if (d->source == ast::SetSource::snapshot)
      snapshot_sets.push_back(static_cast<int>(k));
    else
      g.w.line(fmt::format("(void)set{};", k));
  }
  g.w.line("if (s.has_error()) return;");
  for (int s = 0; s < static_cast<int>(g.p.symbols.size()); ++s)
    if (g.p.symbols[s].kind == SymbolKind::field) emit_field_init(g, s, snapshot_sets);
  for (int s : g.lp.history) {
    if (!lower::is_particle_symbol(g.p, s)) continue;
    g.w.line(fmt::format("for (int i = 0; i < s.n; ++i) {}[i] = {}[i];", g.ex.history(s),
                         g.ex.field_array(s)));
  }
  emit_radius_checks(g);
  g.w.close();
}

void emit_output_interval(Gen& g) {
  g.w.blank();
  g.w.line("// Re-evaluated after every output.");
  g.w.open("double Case::output_interval(const nrt::CaseState<Case>& s) {");
  g.w.line("const auto& P = s.p;");
  g.w.line("const auto& G = s.g;");
  g.w.line("(void)P;");
  g.w.line("(void)G;");
  if (g.p.output && g.p.output->every) {
    ExprContext c;
    c.inline_reductions = true;
    c.user_dt = true;  // `every 10*dt` means the user's dt, not a step clipped to an output
    g.line_directive(g.p.output->every->range);
    g.w.line("return " + g.ex.emit(*g.p.output->every, c) + ";");
  } else {
    g.w.line("return std::numeric_limits<double>::infinity();");
  }
  g.w.close();
}

}  // namespace naut::codegen
