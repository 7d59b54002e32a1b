#include "sema/passes/instantiate.hpp"

#include <algorithm>

#include "ast/clone.hpp"
#include "sema/builtins.hpp"
#include "sema/lookup.hpp"
#include "sema/sites.hpp"
#include "sema/walk.hpp"

namespace naut::sema {

namespace {

using ast::Expr;

struct State {
  bool in_pair = false;  ///< inside a pair instance (body, within or plus)
  std::vector<int> fns;  ///< the fn expansions being built, outermost first
};

int param_index(const std::vector<ast::Ident>& params, const std::string& name) {
  for (std::size_t k = 0; k < params.size(); ++k)
    if (params[k].name == name) return static_cast<int>(k);
  return -1;
}

std::string side_text(ast::Side s) {
  return s == ast::Side::i ? "[i]" : "[j]";
}

class Instantiator {
 public:
  explicit Instantiator(Context& ctx) : ctx_(ctx) {}

  void walk(Expr& e, const State& st) {
    if (auto* c = std::get_if<ast::Call>(&e.node)) {
      if (c->kind == ast::CallKind::function) return fn_call(*c, st);
      if (c->kind == ast::CallKind::pair) return pair_call(e, *c, st);
    }
    for_each_child(e, [&](Expr& child) { walk(child, st); });
  }

 private:
  ast::Symbol& sym(int k) { return ctx_.program.symbols[static_cast<std::size_t>(k)]; }

  // ------------------------------------------------------------------ fn calls

  void fn_call(ast::Call& c, const State& st) {
    if (c.target < 0) return;
    const ast::FnDecl& f = *ctx_.program.functions[static_cast<std::size_t>(c.target)];
    if (std::find(st.fns.begin(), st.fns.end(), c.target) != st.fns.end()) {
      ctx_.error(c.callee_range,
                 "'" + f.name.name + "' calls itself; functions cannot be recursive");
      c.expansion.reset();
      return;
    }
    if (!f.body) return;
    c.expansion = ast::clone(*f.body);
    substitute_fn(*c.expansion, f, c);
    State inner = st;
    inner.fns.push_back(c.target);
    walk(*c.expansion, inner);
  }

  void substitute_fn(Expr& e, const ast::FnDecl& f, const ast::Call& c) {
    if (auto* n = std::get_if<ast::NameRef>(&e.node); n && n->symbol < 0) {
      if (int p = param_index(f.params, n->name); p >= 0) {
        const Expr& arg = *c.args[static_cast<std::size_t>(p)];
        e = std::move(*ast::clone(arg));
        // A pair parameter passed on through a fn keeps its origin (checked per call site).
        if (auto it = ctx_.param_origins.find(&arg); it != ctx_.param_origins.end()) {
          const ParamOrigin origin = it->second;
          ctx_.param_origins[&e] = origin;
        }
        return;
      }
    }
    if (auto* r = std::get_if<ast::PairRef>(&e.node); r && r->symbol < 0) {
      if (int p = param_index(f.params, r->name); p >= 0) {
        const ast::Side side = r->side;
        replace_at_side(e, *c.args[static_cast<std::size_t>(p)], side, false);
        return;
      }
    }
    for_each_child(e, [&](Expr& child) { substitute_fn(child, f, c); });
  }

  /// Replaces `X[side]` (e) by the argument of X at that side, keeping the argument's ranges,
  /// except that with `body_range` a plain name argument takes the range of `X[side]` (a pair
  /// parameter bound to a field: messages about `m[j]` then point at `m[j]` in the body).
  void replace_at_side(Expr& e, const Expr& argument, ast::Side side, bool body_range) {
    const SourceRange written = e.range;
    e = std::move(*ast::clone(argument));
    if (body_range && std::holds_alternative<ast::NameRef>(e.node)) e.range = written;
    to_side(e, side);
  }

  /// Turns the per-particle leaves of `e` into PairRefs at `side`.
  void to_side(Expr& e, ast::Side side) {
    if (auto* n = std::get_if<ast::NameRef>(&e.node); n && n->symbol >= 0) {
      const ast::Symbol& s = sym(n->symbol);
      if (is_per_particle_leaf(s)) {
        e.node = ast::PairRef{s.name, side, n->symbol};
      } else if (is_pair_quantity(s)) {
        ctx_.error(e.range, "'" + n->name +
                                "' already depends on the neighbour; it cannot be taken at " +
                                side_text(side));
      }
      return;
    }
    if (auto* r = std::get_if<ast::PairRef>(&e.node)) {
      if (r->side != side)
        ctx_.error(e.range,
                   "'" + r->name + side_text(r->side) + "' cannot be taken at " + side_text(side));
      return;
    }
    if (auto* c = std::get_if<ast::Call>(&e.node); c && c->expansion) to_side(*c->expansion, side);
    for_each_child(e, [&](Expr& child) { to_side(child, side); });
  }

  // ------------------------------------------------------------------ pair calls

  void pair_call(Expr& e, ast::Call& c, const State& st) {
    if (c.target < 0) return;
    if (st.in_pair) {
      ctx_.error(e.range, "the pair interaction '" + c.callee +
                              "' cannot be called inside a pair interaction");
      return;
    }
    for (auto& a : c.args) walk(*a, st);
    bool pure = true;
    for (auto& a : c.args) pure = check_pure(*a, c.callee) && pure;
    if (!pure) return;  // no instance: the errors are reported, nothing follows from them
    const int index = build_instance(c);
    ast::PairInstance& inst = ctx_.program.pair_instances[static_cast<std::size_t>(index)];
    std::vector<Expr*> body;
    for (auto& l : inst.lets) body.push_back(l.value.get());
    body.push_back(inst.within.get());
    body.push_back(inst.sum.get());
    Expr* plus = inst.plus.get();
    State inner = st;
    inner.in_pair = true;
    for (Expr* part : body)
      if (part) walk(*part, inner);
    if (plus) walk(*plus, inner);
  }

  bool check_pure(const Expr& e, const std::string& pair) {
    if (auto* c = std::get_if<ast::Call>(&e.node)) {
      std::string what;
      if (c->kind == ast::CallKind::reduction)
        what = "a reduction (" + c->builtin + ")";
      else if (c->kind == ast::CallKind::pair)
        what = "another pair interaction ('" + c->callee + "')";
      else if (c->kind == ast::CallKind::builtin && c->builtin == "rand")
        what = "rand()";
      else if (c->kind == ast::CallKind::builtin && is_integrator(c->builtin))
        what = "an integrator (" + c->builtin + ")";
      if (!what.empty()) {
        ctx_.error(e.range,
                   "an argument of the pair interaction '" + pair + "' cannot contain " + what);
        return false;
      }
      if (c->expansion && !check_pure(*c->expansion, pair)) return false;
    }
    bool pure = true;
    for_each_child(e, [&](const Expr& child) { pure = check_pure(child, pair) && pure; });
    return pure;
  }

  int build_instance(ast::Call& c) {
    const ast::PairDecl& p = *ctx_.program.pairs[static_cast<std::size_t>(c.target)];
    const int index = static_cast<int>(ctx_.program.pair_instances.size());
    ctx_.program.pair_instances.emplace_back();
    ast::PairInstance& inst = ctx_.program.pair_instances.back();
    inst.pair = c.target;
    inst.call = &c;
    inst.within_kind = p.within_kind;
    inst.including_self = p.including_self;
    c.instance = index;
    Subst sub{p, c, index, Part::body};
    if (p.within && p.within_kind == ast::WithinKind::expr) {
      inst.within = ast::clone(*p.within);
      substitute(*inst.within, sub);
    }
    for (const auto& l : p.lets) {
      if (!l.value) continue;
      ast::PairInstance::Let let;
      let.value = ast::clone(*l.value);
      substitute(*let.value, sub);
      let.symbol = add_let(l, let.value.get(), c.target);
      sub.lets.emplace_back(l.name.name, let.symbol);
      inst.lets.push_back(std::move(let));
    }
    if (p.sum) {
      inst.sum = ast::clone(*p.sum);
      substitute(*inst.sum, sub);
    }
    if (p.plus) {
      sub.part = Part::plus;
      sub.lets.clear();
      inst.plus = ast::clone(*p.plus);
      substitute(*inst.plus, sub);
    }
    return index;
  }

  int add_let(const ast::LetStmt& l, const Expr* value, int pair) {
    ast::Symbol s;
    s.name = l.name.name;
    s.kind = ast::SymbolKind::let;
    s.type.locality = Locality::pair;
    s.decl = l.name.range;
    s.init = value;
    s.used = true;
    return ctx_.add_symbol(std::move(s), ctx_.pair_module[static_cast<std::size_t>(pair)], -1);
  }

  enum class Part : std::uint8_t { body, plus };
  struct Subst {
    const ast::PairDecl& pair;
    const ast::Call& call;
    int instance;
    Part part;
    std::vector<std::pair<std::string, int>> lets = {};
  };

  const Expr& arg(const Subst& s, int p) { return *s.call.args[static_cast<std::size_t>(p)]; }

  void substitute(Expr& e, const Subst& s) {
    if (auto* n = std::get_if<ast::NameRef>(&e.node); n && n->symbol < 0) {
      for (auto it = s.lets.rbegin(); it != s.lets.rend(); ++it)
        if (it->first == n->name) {
          n->symbol = it->second;
          return;
        }
      if (int p = param_index(s.pair.params, n->name); p >= 0) {
        const SourceRange use = e.range;
        e = std::move(*ast::clone(arg(s, p)));
        if (s.part == Part::body) ctx_.param_origins[&e] = {s.instance, p, use};
        return;
      }
    }
    if (auto* r = std::get_if<ast::PairRef>(&e.node)) return substitute_pair_ref(e, *r, s);
    for_each_child(e, [&](Expr& child) { substitute(child, s); });
  }

  void substitute_pair_ref(Expr& e, ast::PairRef& r, const Subst& s) {
    const ast::Side side = r.side;
    const bool plain = s.part == Part::plus && side == ast::Side::i;
    if (r.symbol >= 0) {
      if (plain) {
        e.node = ast::NameRef{r.name, r.symbol};
      } else if (s.part == Part::plus) {
        ctx_.error(e.range,
                   "'" + r.name +
                       "[j]' cannot be used in the plus term: it is evaluated once per particle i");
        e.node = ast::NameRef{r.name, r.symbol};
      }
      return;
    }
    const int p = param_index(s.pair.params, r.name);
    if (p < 0) return;
    if (plain) {
      e = std::move(*ast::clone(arg(s, p)));
    } else if (s.part == Part::plus) {
      ctx_.error(e.range,
                 "'" + r.name +
                     "[j]' cannot be used in the plus term: it is evaluated once per particle i");
      e = std::move(*ast::clone(arg(s, p)));
    } else {
      replace_at_side(e, arg(s, p), side, true);
    }
  }

  Context& ctx_;
};

}  // namespace

void instantiate(Context& ctx) {
  Instantiator inst(ctx);
  for (const auto& s : collect_sites(ctx)) {
    if (s.kind == SiteKind::boundary) continue;
    inst.walk(*s.expr, State{});
    if (s.where) inst.walk(*s.where, State{});
  }
}

}  // namespace naut::sema
