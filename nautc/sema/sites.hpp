#pragma once
/// Every expression of the case that is evaluated (not a fn/pair body, which are templates),
/// with what it is. Internal to sema: the passes walk these.
#include <string>
#include <vector>

#include "sema/context.hpp"

namespace naut::sema {

enum class SiteKind : std::uint8_t {
  const_init,
  param_init,
  var_init,
  field_init,
  equation,     ///< expr is the rhs, `where` the condition (may be null)
  domain,       ///< label is the key (cell, min, max); not boundary
  boundary,     ///< the domain's boundary entry: names, not values
  lattice_arg,  ///< label is the argument name
  particles_gid,
  seed,
  run,
  output_every,
};

struct Site {
  SiteKind kind = SiteKind::equation;
  int module = 0;
  ast::Expr* expr = nullptr;
  ast::Expr* where = nullptr;  ///< equations only
  int symbol = -1;             ///< inits: the declared symbol (-1 when it was not declared)
  int equation = -1;           ///< equations: index in the step block
  std::string label;
};

/// In order: each module's inits (load order), then the case's items in source order.
std::vector<Site> collect_sites(Context& ctx);

}  // namespace naut::sema
