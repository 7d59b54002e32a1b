#include "sema/sema.hpp"

#include <cassert>

#include "sema/context.hpp"
#include "sema/passes/declare.hpp"
#include "sema/passes/domain.hpp"
#include "sema/passes/fold.hpp"
#include "sema/passes/instantiate.hpp"
#include "sema/passes/kinds.hpp"
#include "sema/passes/load_modules.hpp"
#include "sema/passes/locality.hpp"
#include "sema/passes/particles.hpp"
#include "sema/passes/radius.hpp"
#include "sema/passes/resolve.hpp"
#include "sema/passes/run_output.hpp"
#include "sema/passes/shapes.hpp"
#include "sema/passes/structure.hpp"
#include "sema/passes/usage.hpp"

namespace naut {

bool analyze(ast::Program& program, SourceManager& sources, Diagnostics& diags,
             const SemaOptions& opts) {
  assert(program.modules.size() == 1 &&
         "internal compiler error: analyze() needs the parsed case only");
  sema::Context ctx(program, sources, diags, opts);
  sema::load_modules(ctx);
  sema::check_structure(ctx);
  sema::declare(ctx);
  sema::resolve(ctx);
  sema::check_kinds(ctx);
  sema::instantiate(ctx);
  sema::check_shapes(ctx);
  sema::check_locality(ctx);
  sema::fold_constants(ctx);
  sema::check_domain(ctx);
  sema::check_particles(ctx);
  sema::check_run_output(ctx);
  sema::check_radius(ctx);
  sema::check_usage(ctx);
  ctx.flush();
  return !diags.has_errors();
}

}  // namespace naut
