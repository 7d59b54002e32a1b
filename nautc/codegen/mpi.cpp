// What a case needs to run on MPI ranks beyond the shared generated code: the all-pairs plans.
#include <fmt/format.h>

#include "codegen/gen.hpp"

namespace naut {
namespace codegen {

RingPlan ring_plan(const lower::LoopProgram& lp, const lower::Loop& loop) {
  RingPlan plan;
  const ast::Program& p = *lp.program;
  for (const auto& s : loop.sums) {
    const ast::PairInstance& in = p.pair_instances.at(s.instance);
    if (!plan.at.valid() && in.call) plan.at = in.call->callee_range;
    if (in.within_kind == ast::WithinKind::all && in.including_self) {
      plan.why = "'within all ... including self' is not supported with --mpi yet";
      return plan;
    }
  }
  for (int sym : loop.reads_at_j) {
    if (sym == lp.r_symbol) continue;
    const ast::Symbol& s = p.symbols.at(static_cast<std::size_t>(sym));
    const bool scalar_field = s.kind == ast::SymbolKind::field && s.type.shape == Shape::scalar;
    if (!scalar_field || plan.scalar >= 0) {
      plan.why = fmt::format(
          "within all is not supported with --mpi yet beyond r and one scalar field at j (this "
          "sum reads '{}' at j{})",
          s.name,
          plan.scalar >= 0 ? fmt::format(" as well as '{}'", p.symbols.at(plan.scalar).name) : "");
      plan.scalar = -1;
      return plan;
    }
    plan.scalar = sym;
  }
  plan.ok = true;
  return plan;
}

}  // namespace codegen

std::vector<MpiProblem> mpi_problems(const lower::LoopProgram& program) {
  std::vector<MpiProblem> out;
  for (const auto& st : program.stages) {
    const auto* loop = std::get_if<lower::Loop>(&st);
    if (!loop || loop->kind != lower::LoopKind::all_pairs) continue;
    const codegen::RingPlan plan = codegen::ring_plan(program, *loop);
    if (!plan.ok) out.push_back({plan.at, plan.why});
  }
  return out;
}

}  // namespace naut
