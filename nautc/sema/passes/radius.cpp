#include "sema/passes/radius.hpp"

#include <algorithm>

#include "sema/evaluate.hpp"

namespace naut::sema {

void check_radius(Context& ctx) {
  const double cell =
      ctx.cell_size.empty() ? 0 : *std::min_element(ctx.cell_size.begin(), ctx.cell_size.end());
  for (const auto& inst : ctx.program.pair_instances) {
    if (inst.within_kind != ast::WithinKind::expr || !inst.within) continue;
    const ast::Expr& w = *inst.within;
    if (!w.type.known() || w.type.shape != Shape::scalar || w.type.locality != Locality::constant)
      continue;
    auto v = evaluate(ctx, w);
    if (!v) continue;
    const std::string& name = inst.call->callee;
    std::string message;
    if (v->v[0] <= 0)
      message = "the interaction radius of '" + name + "' must be positive, not " +
                format_number(v->v[0]);
    else if (cell > 0 && v->v[0] > cell)
      message = "the interaction radius of '" + name + "' (" + format_number(v->v[0]) +
                ") is larger than the cell size (" + format_number(cell) +
                "); neighbours are only searched in adjacent cells";
    if (message.empty()) continue;
    if (ctx.error(w.range, message))
      ctx.note(inst.call->callee_range, "'" + name + "' is called here");
  }
}

}  // namespace naut::sema
