#include "sema/passes/locality.hpp"

#include "sema/builtins.hpp"
#include "sema/lookup.hpp"
#include "sema/sites.hpp"
#include "sema/walk.hpp"

namespace naut::sema {

namespace {

using ast::Expr;

struct Rules {
  std::string what;  ///< "a const's value", … for "cannot be used in WHAT"
  bool reductions = false, pairs = false, rand = false, integrators = false;
  bool in_pair = false, in_plus = false, in_within = false;
};

class Checker {
 public:
  explicit Checker(Context& ctx) : ctx_(ctx) {}

  void walk(const Expr& e, const Rules& r) {
    if (r.in_pair && ctx_.param_origins.count(&e)) return param_origin(e);
    if (auto* n = std::get_if<ast::NameRef>(&e.node)) return name(e, *n, r);
    if (auto* p = std::get_if<ast::PairRef>(&e.node)) return pair_ref(e, *p, r);
    if (auto* c = std::get_if<ast::Call>(&e.node)) return call(e, *c, r);
    for_each_child(e, [&](const Expr& child) { walk(child, r); });
  }

 private:
  const ast::Symbol& sym(int k) const { return ctx_.program.symbols[static_cast<std::size_t>(k)]; }

  void name(const Expr& e, const ast::NameRef& n, const Rules& r) {
    if (n.symbol < 0) return;
    const ast::Symbol& s = sym(n.symbol);
    if (is_pair_quantity(s) && s.kind == ast::SymbolKind::builtin) {
      if (r.in_within)
        ctx_.error(e.range, "'" + s.name + "' cannot be used in the interaction radius");
      else if (r.in_plus)
        ctx_.error(
            e.range,
            "'" + s.name + "' cannot be used in the plus term: it is evaluated once per particle");
      else if (!r.in_pair)
        ctx_.error(e.range, "'" + s.name + "' is only defined inside a pair body");
    } else if (r.in_pair && !r.in_plus && is_per_particle_leaf(s)) {
      ctx_.error(e.range, "'" + s.name + "' is per-particle: inside a pair body write '" + s.name +
                              "[i]' or '" + s.name + "[j]'");
    }
  }

  void pair_ref(const Expr& e, const ast::PairRef& p, const Rules& r) {
    const std::string text = p.name + (p.side == ast::Side::i ? "[i]" : "[j]");
    if (r.in_plus)
      ctx_.error(
          e.range,
          "'" + text + "' cannot be used in the plus term: it is evaluated once per particle i");
    else if (!r.in_pair)
      ctx_.error(e.range, "'" + text + "' can only be used inside a pair body");
  }

  void param_origin(const Expr& e) {
    const ParamOrigin& o = ctx_.param_origins.at(&e);
    if (!e.type.known() || e.type.locality <= Locality::global) return;
    const auto& inst = ctx_.program.pair_instances[static_cast<std::size_t>(o.instance)];
    const ast::PairDecl& p = *ctx_.program.pairs[static_cast<std::size_t>(inst.pair)];
    const std::string& param = p.params[static_cast<std::size_t>(o.param)].name;
    if (ctx_.error(e.range, "this argument of '" + inst.call->callee +
                                "' is per-particle, but the pair body uses '" + param +
                                "' without [i] or [j]"))
      ctx_.note(o.use,
                "'" + param + "' is used here; write '" + param + "[i]' or '" + param + "[j]'");
  }

  void call(const Expr& e, const ast::Call& c, const Rules& r) {
    const bool pair_ctx = r.in_pair || r.in_plus;
    switch (c.kind) {
      case ast::CallKind::function:
        if (!c.expansion) return;
        ctx_.enter_call(c.callee, e.range);
        walk(*c.expansion, r);
        ctx_.leave_call();
        return;
      case ast::CallKind::pair:
        if (!pair_ctx && !r.pairs)
          ctx_.error(e.range, "the pair interaction '" + c.callee + "' cannot be used in " +
                                  r.what + "; only in step equations");
        if (c.instance >= 0 && !pair_ctx) {
          ctx_.enter_call(c.callee, e.range);
          instance(c.instance, r);
          ctx_.leave_call();
        }
        return;
      case ast::CallKind::reduction:
        if (pair_ctx)
          ctx_.error(e.range,
                     "a reduction (" + c.builtin + ") cannot be used inside a pair interaction");
        else if (!r.reductions)
          ctx_.error(e.range, "a reduction (" + c.builtin + ") cannot be used in " + r.what);
        break;
      case ast::CallKind::builtin:
        builtin(e, c, r, pair_ctx);
        break;
      default:
        break;
    }
    for (const auto& a : c.args)
      if (a) walk(*a, r);
  }

  void builtin(const Expr& e, const ast::Call& c, const Rules& r, bool pair_ctx) {
    if (c.builtin == "rand") {
      if (pair_ctx)
        ctx_.error(e.range, "rand() cannot be used inside a pair interaction");
      else if (!r.rand)
        ctx_.error(e.range, "rand() cannot be used in " + r.what);
      return;
    }
    if (!is_integrator(c.builtin)) return;
    if (pair_ctx || !r.integrators) {
      ctx_.error(e.range, "the integrator " + c.builtin +
                              "() can only be used on the right side of a step equation");
      return;
    }
    const std::size_t k = c.builtin == "corrector" ? 0 : c.builtin == "verlet_v" ? 1 : 9;
    if (k >= c.args.size() || !c.args[k]) return;
    auto* n = std::get_if<ast::NameRef>(&c.args[k]->node);
    const bool ok = n && n->symbol >= 0 &&
                    (sym(n->symbol).kind == ast::SymbolKind::field ||
                     sym(n->symbol).kind == ast::SymbolKind::var || sym(n->symbol).name == "r");
    if (!ok && c.args[k]->type.known())
      ctx_.error(
          c.args[k]->range,
          std::string(k == 0 ? "the first" : "the second") + " argument of " + c.builtin +
              "() must be a field, a var or r: it uses the value before its last assignment");
  }

  void instance(int index, const Rules& outer) {
    const auto& inst = ctx_.program.pair_instances[static_cast<std::size_t>(index)];
    Rules r;
    r.what = outer.what;
    r.in_pair = true;
    for (const auto& l : inst.lets)
      if (l.value) walk(*l.value, r);
    if (inst.sum) walk(*inst.sum, r);
    if (inst.within) {
      Rules w = r;
      w.in_within = true;
      walk(*inst.within, w);
    }
    if (inst.plus) {
      Rules p = r;
      p.in_pair = false;
      p.in_plus = true;
      walk(*inst.plus, p);
    }
  }

  Context& ctx_;
};

// ---------------------------------------------------------------- context limits

const Expr* culprit(const Expr& e, Locality limit) {
  if (e.type.locality <= limit) return nullptr;
  if (auto* c = std::get_if<ast::Call>(&e.node)) {
    if (c->kind == ast::CallKind::function && c->expansion) {
      const Expr* inner = culprit(*c->expansion, limit);
      return inner ? inner : &e;
    }
    if (c->kind != ast::CallKind::builtin || c->builtin == "rand") return &e;
  }
  const Expr* found = nullptr;
  for_each_child(e, [&](const Expr& child) {
    if (!found) found = culprit(child, limit);
  });
  return found ? found : &e;
}

std::string describe_culprit(const Context& ctx, const Expr& e) {
  if (auto* n = std::get_if<ast::NameRef>(&e.node); n && n->symbol >= 0) {
    const ast::Symbol& s = ctx.program.symbols[static_cast<std::size_t>(n->symbol)];
    if (s.kind == ast::SymbolKind::builtin)
      return "'" + s.name + "' is " + locality_name(s.type.locality);
    return "'" + n->name + "' is a " + kind_word(s);
  }
  if (auto* c = std::get_if<ast::Call>(&e.node)) {
    if (c->kind == ast::CallKind::reduction) return c->builtin + "(…) is global";
    if (c->kind == ast::CallKind::builtin) return c->builtin + "() is per-particle";
    return c->callee + "(…) is per-particle";
  }
  return "this is " + locality_name(e.type.locality);
}

Rules rules_for(const Site& s) {
  Rules r;
  switch (s.kind) {
    case SiteKind::const_init:
      r.what = "a const";
      break;
    case SiteKind::param_init:
      r.what = "a param";
      break;
    case SiteKind::var_init:
      r.what = "the initial value of a var";
      break;
    case SiteKind::field_init:
      r.what = "the initial value of a field";
      r.rand = true;
      break;
    case SiteKind::equation:
      r.what = "an equation";
      r.reductions = r.pairs = r.rand = r.integrators = true;
      break;
    case SiteKind::domain:
      r.what = "the domain";
      break;
    case SiteKind::lattice_arg:
      r.what = "a lattice";
      break;
    case SiteKind::particles_gid:
      r.what = "a particle set's gid";
      break;
    case SiteKind::seed:
      r.what = "the seed";
      break;
    case SiteKind::run:
      r.what = "the end of the run";
      break;
    default:
      r.what = "the output interval";
      break;
  }
  return r;
}

struct Limit {
  Locality limit = Locality::pair;
  std::string head;  ///< "const 'x' must be a compile-time constant"
  std::string tail;  ///< appended after the culprit
};

Limit limit_for(const Context& ctx, const Site& s) {
  const std::string q = "'" + s.label + "'";
  switch (s.kind) {
    case SiteKind::const_init:
      return {Locality::constant, "const " + q + " must be a compile-time constant", ""};
    case SiteKind::param_init:
      return {Locality::param, "param " + q + " can only depend on consts and params", ""};
    case SiteKind::var_init:
      return {Locality::global, "the initial value of var " + q + " must be global", ""};
    case SiteKind::domain:
      return {Locality::param, "the domain's " + q + " must be a constant or a param", ""};
    case SiteKind::lattice_arg:
      return {Locality::param, "the lattice's " + q + " must be a constant or a param", ""};
    case SiteKind::particles_gid:
      return {Locality::constant, "the gid of particle set " + q + " must be a constant", ""};
    case SiteKind::seed:
      return {Locality::constant, "the seed must be a constant", ""};
    case SiteKind::run:
      return {Locality::param, "the end of the run must be a constant or a param", ""};
    case SiteKind::output_every:
      return {Locality::global, "the output interval must be global", "; use a reduction"};
    case SiteKind::equation: {
      const int lhs = ctx.equation_lhs[static_cast<std::size_t>(s.equation)];
      if (lhs < 0 ||
          ctx.program.symbols[static_cast<std::size_t>(lhs)].kind != ast::SymbolKind::var)
        break;
      return {Locality::global, "var " + q + " cannot take a per-particle value",
              "; use a reduction: sum(…), mean(…), max(…) or min(…)"};
    }
    default:
      break;
  }
  return {};
}

/// Whether `e` is a call the walker already reported as not allowed under `r`.
bool already_reported(const Expr& e, const Rules& r) {
  auto* c = std::get_if<ast::Call>(&e.node);
  if (!c) return false;
  if (c->kind == ast::CallKind::reduction) return !r.reductions;
  if (c->kind == ast::CallKind::pair) return !r.pairs;
  return c->kind == ast::CallKind::builtin && c->builtin == "rand" && !r.rand;
}

void check_limit(Context& ctx, const Expr& e, const Limit& l, const Rules& r) {
  if (!e.type.known() || e.type.locality <= l.limit) return;
  const Expr* c = culprit(e, l.limit);
  if (already_reported(*c, r)) return;
  ctx.error(c->range, l.head + ", but " + describe_culprit(ctx, *c) + l.tail);
}

void check_where(Context& ctx, const Site& s, const Rules& r) {
  const int lhs = ctx.equation_lhs[static_cast<std::size_t>(s.equation)];
  if (lhs < 0 || ctx.program.symbols[static_cast<std::size_t>(lhs)].kind != ast::SymbolKind::var)
    return;
  check_limit(ctx, *s.where,
              {Locality::global,
               "the condition of an equation for var '" + s.label + "' must be global", ""},
              r);
}

}  // namespace

void check_locality(Context& ctx) {
  Checker checker(ctx);
  for (const auto& s : collect_sites(ctx)) {
    if (s.kind == SiteKind::boundary) continue;
    Rules r = rules_for(s);
    checker.walk(*s.expr, r);
    check_limit(ctx, *s.expr, limit_for(ctx, s), r);
    if (!s.where) continue;
    r.integrators = false;
    checker.walk(*s.where, r);
    check_where(ctx, s, r);
  }
}

}  // namespace naut::sema
