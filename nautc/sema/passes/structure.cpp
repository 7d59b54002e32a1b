#include "sema/passes/structure.hpp"

#include <cmath>

namespace naut::sema {

namespace {

std::string item_word(const ast::ItemNode& node) {
  static_assert(std::variant_size_v<ast::ItemNode> == 12);
  static const char* words[] = {"dimensions", "use", "seed", "global", "field", "domain",
                                "particles",  "fn",  "pair", "step",   "run",   "output"};
  if (auto* g = std::get_if<ast::GlobalDecl>(&node))
    return g->kind == ast::GlobalKind::const_  ? "const"
           : g->kind == ast::GlobalKind::param ? "param"
                                               : "var";
  return words[node.index()];
}

void check_module_items(Context& ctx, int m) {
  for (const auto& item : ctx.program.modules[static_cast<std::size_t>(m)].items) {
    if (allowed_in_module(item)) continue;
    ctx.error(item.range, "a module may only contain use, const, param, fn and pair; '" +
                              item_word(item.node) + "' belongs in the case");
  }
}

void set_dimensions(Context& ctx) {
  const auto& items = ctx.program.modules.front().items;
  const ast::Item* found = nullptr;
  for (const auto& item : items) {
    if (!std::holds_alternative<ast::Dimensions>(item.node)) continue;
    if (found) {
      if (ctx.error(item.range, "'dimensions' is given twice"))
        ctx.note(found->range, "first given here");
      continue;
    }
    found = &item;
  }
  if (!found) {
    const std::string msg = "the case must start with 'dimensions N' (N = 1, 2 or 3)";
    if (items.empty())
      ctx.error_at_file(ctx.case_path(), msg);
    else
      ctx.error(items.front().range, msg);
    return;
  }
  if (found != &items.front()) ctx.error(found->range, "'dimensions' must be the first statement");
  const int d = std::get<ast::Dimensions>(found->node).value;
  if (d < 1 || d > 3) {
    ctx.error(found->range, "the dimension must be 1, 2 or 3, not " + std::to_string(d));
    return;
  }
  ctx.dim = d;
  ctx.dim_known = true;
}

template <class T>
void single(Context& ctx, const char* word, const T*& slot, const ast::Item& item) {
  const T& node = std::get<T>(item.node);
  if (!slot) {
    slot = &node;
    return;
  }
  for (const auto& other : ctx.program.modules.front().items) {
    if (std::get_if<T>(&other.node) != slot) continue;
    if (ctx.error(item.range, std::string("the case has more than one '") + word + "'"))
      ctx.note(other.range, "the first one is here");
    break;
  }
}

void missing(Context& ctx, bool absent, const std::string& message) {
  if (absent) ctx.error_at_file(ctx.case_path(), message);
}

void collect_case_items(Context& ctx) {
  auto& p = ctx.program;
  for (const auto& item : p.modules.front().items) {
    const auto& n = item.node;
    if (std::holds_alternative<ast::Seed>(n)) single(ctx, "seed", p.seed, item);
    if (std::holds_alternative<ast::DomainDecl>(n)) single(ctx, "domain", p.domain, item);
    if (std::holds_alternative<ast::StepDecl>(n)) single(ctx, "step", p.step, item);
    if (std::holds_alternative<ast::RunDecl>(n)) single(ctx, "run", p.run, item);
    if (std::holds_alternative<ast::OutputDecl>(n)) single(ctx, "output", p.output, item);
    if (auto* ps = std::get_if<ast::ParticlesDecl>(&n)) p.particle_sets.push_back(ps);
  }
  missing(ctx, !p.domain, "the case has no 'domain { cell = … min = … max = … boundary = … }'");
  missing(ctx, p.particle_sets.empty(), "the case has no particles: add a 'particles' statement");
  missing(ctx, !p.step, "the case has no 'step { … }' block");
  missing(ctx, !p.run,
          "the case has no 'run' statement: add 'run until t >= …' or 'run for N steps'");
}

}  // namespace

bool allowed_in_module(const ast::Item& item) {
  if (auto* g = std::get_if<ast::GlobalDecl>(&item.node)) return g->kind != ast::GlobalKind::var;
  return std::holds_alternative<ast::Use>(item.node) ||
         std::holds_alternative<ast::FnDecl>(item.node) ||
         std::holds_alternative<ast::PairDecl>(item.node);
}

void check_structure(Context& ctx) {
  set_dimensions(ctx);
  ctx.program.dimensions = ctx.dim;
  for (int m = 1; m < static_cast<int>(ctx.program.modules.size()); ++m) check_module_items(ctx, m);
  collect_case_items(ctx);
}

}  // namespace naut::sema
