#include "sema/passes/particles.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sema/evaluate.hpp"
#include "sema/lookup.hpp"
#include "sema/passes/typer.hpp"

namespace naut::sema {

namespace {

bool shape_ok(Context& ctx, const ast::NamedArg& a, bool scalar_ok) {
  const Type t = a.value->type;
  if (!t.known()) return false;
  if (t.shape == Shape::vector && (t.dim == ctx.dim || !ctx.dim_known)) return true;
  if (t.shape == Shape::scalar && (scalar_ok || ctx.dim == 1)) return true;
  const std::string d = std::to_string(ctx.dim);
  ctx.error(a.value->range, "the lattice's '" + a.name.name + "' must be " +
                                (scalar_ok ? "a scalar or " : "") + "a vector of " + d +
                                " components in a " + d + "-D case, not " + a_shape(t));
  return false;
}

void check_lattice_values(Context& ctx, const ast::ParticlesDecl& p,
                          const std::map<std::string, const ast::NamedArg*>& args) {
  const auto *size = args.at("size"), *spacing = args.at("spacing");
  const auto s = fold_per_axis(ctx, *size->value), h = fold_per_axis(ctx, *spacing->value);
  for (std::size_t k = 0; k < h.size(); ++k)
    if (h[k] <= 0) {
      ctx.error(spacing->value->range,
                "the lattice spacing must be positive, not " + format_number(h[k]));
      return;
    }
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] < 0) {
      ctx.error(size->value->range,
                "the lattice size must not be negative (" + format_number(s[k]) + ")");
      return;
    }
  if (s.empty() || h.empty()) return;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (std::floor(s[k] / h[k]) < 1) {
      ctx.warning(size->value->range, "particle set '" + p.name.name + "' is empty: its size" +
                                          (ctx.dim > 1 ? std::string(" along ") + "xyz"[k] : "") +
                                          " (" + format_number(s[k]) +
                                          ") is less than its spacing (" + format_number(h[k]) +
                                          ")");
      return;
    }
}

void check_lattice(Context& ctx, const ast::ParticlesDecl& p) {
  static const std::vector<std::string> names = {"origin", "size", "spacing"};
  std::map<std::string, const ast::NamedArg*> args;
  for (const auto& a : p.args) {
    if (!a.value) continue;
    if (std::find(names.begin(), names.end(), a.name.name) == names.end()) {
      ctx.error(a.name.range, "unknown lattice argument '" + a.name.name + "'" +
                                  did_you_mean(a.name.name, names) +
                                  " (the arguments are origin, size and spacing)");
      continue;
    }
    auto [it, fresh] = args.emplace(a.name.name, &a);
    if (!fresh &&
        ctx.error(a.name.range, "the lattice argument '" + a.name.name + "' is given twice"))
      ctx.note(it->second->name.range, "first given here");
  }
  bool ok = true;
  for (const auto& n : names) {
    auto it = args.find(n);
    if (it == args.end()) {
      ctx.error(p.name.range,
                "the lattice of particle set '" + p.name.name + "' has no '" + n + "'");
      ok = false;
    } else {
      ok = shape_ok(ctx, *it->second, n == "spacing") && ok;
    }
  }
  if (ok) check_lattice_values(ctx, p, args);
}

void check_gid(Context& ctx, const ast::ParticlesDecl& p) {
  const ast::Expr& g = *p.gid;
  if (!g.type.known()) return;
  if (g.type.shape != Shape::scalar) {
    ctx.error(g.range, "a gid is a scalar, not " + a_shape(g.type));
    return;
  }
  if (g.type.locality != Locality::constant) return;  // reported by the locality pass
  auto v = evaluate(ctx, g);
  if (v && (v->v[0] < 0 || std::floor(v->v[0]) != v->v[0] || v->v[0] > 2147483647.0))
    ctx.error(g.range, "a gid must be a non-negative integer, not " + format_number(v->v[0]));
}

}  // namespace

void check_particles(Context& ctx) {
  for (const ast::ParticlesDecl* p : ctx.program.particle_sets) {
    if (p->source == ast::SetSource::lattice)
      check_lattice(ctx, *p);
    else if (p->path.empty())
      ctx.error(p->path_range.valid() ? p->path_range : p->name.range,
                std::string("the ") + (p->source == ast::SetSource::file ? "file" : "snapshot") +
                    " name is empty");
    if (p->gid) check_gid(ctx, *p);
  }
}

}  // namespace naut::sema
