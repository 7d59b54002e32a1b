// Case::step's global statements: an equation of a var or dt, and a reduction over the particles.
#include <fmt/format.h>

#include "codegen/gen.hpp"

namespace naut::codegen {

using lower::Assign;
using lower::TargetKind;
using Where = ExprContext::Where;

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

}  // namespace naut::codegen
