#include "sema/sites.hpp"

#include "sema/passes/structure.hpp"

namespace naut::sema {

namespace {

int symbol_of(const Context& ctx, int m, const std::string& name, const ast::Expr* init) {
  const auto& names = ctx.scope(m).names;
  auto it = names.find(name);
  if (it == names.end() || it->second.kind != EntityKind::symbol) return -1;
  const int k = it->second.index;
  return ctx.program.symbols[static_cast<std::size_t>(k)].init == init ? k : -1;
}

void add(std::vector<Site>& out, SiteKind kind, int m, ast::Expr* e, std::string label = {}) {
  if (!e) return;
  Site s;
  s.kind = kind;
  s.module = m;
  s.expr = e;
  s.label = std::move(label);
  out.push_back(std::move(s));
}

void add_globals(const Context& ctx, std::vector<Site>& out, int m, ast::GlobalDecl& g) {
  static const SiteKind kinds[] = {SiteKind::const_init, SiteKind::param_init, SiteKind::var_init};
  for (auto& b : g.items) {
    add(out, kinds[static_cast<int>(g.kind)], m, b.value.get(), b.name.name);
    if (!out.empty() && out.back().expr == b.value.get())
      out.back().symbol = symbol_of(ctx, m, b.name.name, b.value.get());
  }
}

void add_case_item(const Context& ctx, std::vector<Site>& out, ast::Item& item) {
  if (auto* f = std::get_if<ast::FieldDecl>(&item.node)) {
    add(out, SiteKind::field_init, 0, f->init.get(), f->name.name);
    if (f->init) out.back().symbol = symbol_of(ctx, 0, f->name.name, f->init.get());
  } else if (auto* d = std::get_if<ast::DomainDecl>(&item.node)) {
    if (d != ctx.program.domain) return;
    for (auto& e : d->entries)
      add(out, e.key.name == "boundary" ? SiteKind::boundary : SiteKind::domain, 0, e.value.get(),
          e.key.name);
  } else if (auto* p = std::get_if<ast::ParticlesDecl>(&item.node)) {
    for (auto& a : p->args) add(out, SiteKind::lattice_arg, 0, a.value.get(), a.name.name);
    add(out, SiteKind::particles_gid, 0, p->gid.get(), p->name.name);
  } else if (auto* s = std::get_if<ast::Seed>(&item.node)) {
    if (s != ctx.program.seed) return;
    add(out, SiteKind::seed, 0, s->value.get());
  } else if (auto* st = std::get_if<ast::StepDecl>(&item.node)) {
    if (st != ctx.program.step) return;
    for (std::size_t k = 0; k < st->equations.size(); ++k) {
      auto& eq = st->equations[k];
      add(out, SiteKind::equation, 0, eq.rhs.get(), eq.lhs.name);
      if (!eq.rhs) continue;
      out.back().where = eq.where.get();
      out.back().equation = static_cast<int>(k);
    }
  } else if (auto* r = std::get_if<ast::RunDecl>(&item.node)) {
    if (r != ctx.program.run) return;
    add(out, SiteKind::run, 0, r->value.get());
  } else if (auto* o = std::get_if<ast::OutputDecl>(&item.node)) {
    if (o != ctx.program.output) return;
    add(out, SiteKind::output_every, 0, o->every.get());
  }
}

}  // namespace

std::vector<Site> collect_sites(Context& ctx) {
  std::vector<Site> out;
  const int n = static_cast<int>(ctx.program.modules.size());
  for (int step = 0; step < n; ++step) {
    const int m = step + 1 < n ? step + 1 : 0;  // modules first, the case last
    for (auto& item : ctx.program.modules[static_cast<std::size_t>(m)].items) {
      if (m != 0 && !allowed_in_module(item)) continue;
      if (auto* g = std::get_if<ast::GlobalDecl>(&item.node))
        add_globals(ctx, out, m, *g);
      else if (m == 0)
        add_case_item(ctx, out, item);
    }
  }
  return out;
}

}  // namespace naut::sema
