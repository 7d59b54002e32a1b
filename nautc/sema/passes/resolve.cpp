#include "sema/passes/resolve.hpp"

#include "sema/builtins.hpp"
#include "sema/lookup.hpp"
#include "sema/sites.hpp"
#include "sema/walk.hpp"

namespace naut::sema {

namespace {

struct Local {
  /// hidden: a let seen from `within` or `plus`, where lets do not exist.
  enum class Kind : std::uint8_t { param, let, hidden } kind = Kind::param;
  std::string name;
  SourceRange decl;
};

class Resolver {
 public:
  explicit Resolver(Context& ctx) : ctx_(ctx) {}

  void site(const Site& s) {
    m_ = s.module;
    init_ = s.symbol;
    locals_.clear();
    if (s.kind == SiteKind::boundary) return;
    expr(*s.expr);
    if (s.where) expr(*s.where);
    init_ = -1;
  }

  void fn(int k) {
    const ast::FnDecl& f = *ctx_.program.functions[static_cast<std::size_t>(k)];
    m_ = ctx_.function_module[static_cast<std::size_t>(k)];
    locals_.clear();
    for (const auto& p : f.params) add_local(p, Local::Kind::param);
    if (f.body) expr(*f.body);
  }

  void pair(int k) {
    auto& p = const_cast<ast::PairDecl&>(*ctx_.program.pairs[static_cast<std::size_t>(k)]);
    m_ = ctx_.pair_module[static_cast<std::size_t>(k)];
    locals_.clear();
    for (const auto& q : p.params) add_local(q, Local::Kind::param);
    const std::size_t params = locals_.size();
    for (const auto& l : p.lets)
      locals_.push_back({Local::Kind::hidden, l.name.name, l.name.range});
    part_ = "the interaction radius";
    if (p.within) expr(*p.within);
    part_ = "the plus term";
    if (p.plus) expr(*p.plus);
    locals_.resize(params);
    for (auto& l : p.lets) {
      if (l.value) expr(*l.value);
      add_local(l.name, Local::Kind::let);
    }
    if (p.sum) expr(*p.sum);
  }

 private:
  void add_local(const ast::Ident& id, Local::Kind kind) {
    const char* what = kind == Local::Kind::param ? "parameter" : "let";
    if (ctx_.builtins.count(id.name)) {
      ctx_.error(id.range, "'" + id.name + "' is a built-in name and cannot be a " + what);
      return;
    }
    if (const Local* l = local(id.name)) {
      if (ctx_.error(id.range, "'" + id.name + "' is already declared in this " +
                                   (kind == Local::Kind::param ? "parameter list" : "pair")))
        ctx_.note(l->decl, "'" + id.name + "' was declared here");
      return;
    }
    locals_.push_back({kind, id.name, id.range});
  }

  const Local* local(const std::string& name) const {
    for (auto it = locals_.rbegin(); it != locals_.rend(); ++it)
      if (it->name == name) return &*it;
    return nullptr;
  }

  /// Reports a let used where it does not exist; true when `l` is such a let.
  bool hidden(const Local* l, SourceRange range) {
    if (!l || l->kind != Local::Kind::hidden) return false;
    ctx_.error(range, "'" + l->name + "' is a let of the pair body; it does not exist in " + part_);
    return true;
  }

  void expr(ast::Expr& e) {
    if (auto* n = std::get_if<ast::NameRef>(&e.node)) return name(e, *n);
    if (auto* p = std::get_if<ast::PairRef>(&e.node)) return pair_ref(e, *p);
    if (auto* mb = std::get_if<ast::Member>(&e.node)) return member(e, *mb);
    if (auto* c = std::get_if<ast::Call>(&e.node)) {
      for (auto& a : c->args)
        if (a) expr(*a);
      return call(e, *c);
    }
    for_each_child(e, [&](ast::Expr& child) { expr(child); });
  }

  ast::Symbol& sym(int k) { return ctx_.program.symbols[static_cast<std::size_t>(k)]; }

  /// Looks a value name up; reports and returns -1 when it does not name a usable symbol.
  int value_symbol(const std::string& n, SourceRange range) {
    Lookup l = lookup_name(ctx_, m_, n);
    if (!l.ambiguous.empty()) {
      std::string list;
      for (std::size_t k = 0; k < l.ambiguous.size(); ++k)
        list += (k ? " or '" : "'") + l.ambiguous[k] + "'";
      ctx_.error(range, "'" + n + "' is ambiguous: it may be " + list);
      return -1;
    }
    switch (l.entity.kind) {
      case EntityKind::symbol:
        break;
      case EntityKind::function:
      case EntityKind::pair:
        ctx_.error(range,
                   "'" + n + "' is a " +
                       (l.entity.kind == EntityKind::pair ? "pair interaction" : "function") +
                       "; call it with arguments: " + n + "(…)");
        return -1;
      case EntityKind::module:
        ctx_.error(range, "'" + n + "' is a module; write '" + n + ".NAME' for one of its names");
        return -1;
      case EntityKind::particle_set:
        ctx_.error(range, "'" + n + "' is a particle set, not a value");
        return -1;
      default:
        unknown(range, n, false);
        return -1;
    }
    const int k = l.entity.index;
    sym(k).used = true;
    if (!within_dimension(n, range) || !check_order(k, range)) return -1;
    return k;
  }

  bool within_dimension(const std::string& n, SourceRange range) {
    const int axis = n == "e_y" ? 1 : n == "e_z" ? 2 : 0;
    if (axis < ctx_.dim || !ctx_.dim_known) return true;
    ctx_.error(range, "'" + n + "' does not exist in a " + std::to_string(ctx_.dim) + "-D case");
    return false;
  }

  bool check_order(int k, SourceRange range) {
    if (init_ < 0) return true;
    const SymbolInfo& used = ctx_.info[static_cast<std::size_t>(k)];
    const SymbolInfo& self = ctx_.info[static_cast<std::size_t>(init_)];
    if (used.module != self.module || used.order < self.order) return true;
    const auto& s = sym(k);
    if (k == init_) {
      ctx_.error(range, "'" + s.name + "' is defined in terms of itself");
    } else if (ctx_.error(range, "'" + s.name + "' is used before its declaration")) {
      ctx_.note(s.decl, "'" + s.name + "' is declared here");
    }
    return false;
  }

  void unknown(SourceRange range, const std::string& n, bool function) {
    auto candidates = visible_names(ctx_, m_, function);
    if (!function)
      for (const auto& l : locals_) candidates.push_back(l.name);
    ctx_.error(range, std::string(function ? "unknown function '" : "unknown name '") + n + "'" +
                          did_you_mean(n, candidates));
  }

  void name(ast::Expr& e, ast::NameRef& n) {
    const Local* l = local(n.name);
    if (hidden(l, e.range) || l) return;
    n.symbol = value_symbol(n.name, e.range);
  }

  void pair_ref(ast::Expr& e, ast::PairRef& p) {
    const char* side = p.side == ast::Side::i ? "[i]" : "[j]";
    if (const Local* l = local(p.name)) {
      if (hidden(l, e.range)) return;
      if (l->kind == Local::Kind::let)
        ctx_.error(e.range, "'" + p.name + "' is a let of this pair; write it without " + side);
      return;
    }
    const int k = value_symbol(p.name, e.range);
    if (k < 0) return;
    if (!is_per_particle_leaf(sym(k))) {
      const ast::Symbol& s = sym(k);
      const std::string what =
          s.kind == ast::SymbolKind::builtin ? locality_name(s.type.locality) : "a " + kind_word(s);
      ctx_.error(e.range, "'" + p.name + "' is " + what +
                              ", not a per-particle value; write it without " + side);
      return;
    }
    p.symbol = k;
  }

  void member(ast::Expr& e, ast::Member& mb) {
    auto* base = mb.base ? std::get_if<ast::NameRef>(&mb.base->node) : nullptr;
    if (base && !local(base->name) && ctx_.scope(m_).failed_uses.count(base->name)) {
      e.node = ast::NameRef{base->name + "." + mb.member, -1};  // the failed `use` is reported
      return;
    }
    if (base && !local(base->name) && used_module(ctx_, m_, base->name) < 0 &&
        lookup_name(ctx_, m_, base->name).entity.kind == EntityKind::none && loaded(base->name)) {
      ctx_.error(e.range,
                 "module '" + base->name + "' is not used here; add 'use " + base->name + "'");
      e.node = ast::NameRef{base->name + "." + mb.member, -1};
      return;
    }
    if (!base || local(base->name) || used_module(ctx_, m_, base->name) < 0) {
      if (mb.base) expr(*mb.base);
      return;
    }
    const std::string qualified = base->name + "." + mb.member;
    const int u = used_module(ctx_, m_, base->name);
    const auto& names = ctx_.scope(u).names;
    if (names.find(mb.member) == names.end()) {
      std::vector<std::string> candidates;
      for (const auto& [n, ent] : names) candidates.push_back(n);
      ctx_.error(mb.member_range, "module '" + base->name + "' has no '" + mb.member + "'" +
                                      did_you_mean(mb.member, candidates));
      e.node = ast::NameRef{qualified, -1};
      return;
    }
    const int k = value_symbol(qualified, e.range);
    e.node = ast::NameRef{qualified, k};
  }

  bool loaded(const std::string& module) const {
    for (std::size_t k = 1; k < ctx_.scopes.size(); ++k)
      if (ctx_.scopes[k].name == module) return true;
    return false;
  }

  void call(ast::Expr& e, ast::Call& c) {
    if (auto dot = c.callee.find('.');
        dot != std::string::npos && ctx_.scope(m_).failed_uses.count(c.callee.substr(0, dot)))
      return;  // the failed `use` is reported
    if (local(c.callee)) {
      ctx_.error(c.callee_range, "'" + c.callee + "' is a parameter, not a function");
      return;
    }
    if (c.callee.find('.') == std::string::npos && is_builtin_function(c.callee))
      return builtin_call(e, c);
    Lookup l = lookup_name(ctx_, m_, c.callee);
    if (!l.ambiguous.empty()) {
      ctx_.error(c.callee_range, "'" + c.callee + "' is ambiguous: it may be '" + l.ambiguous[0] +
                                     "' or '" + l.ambiguous[1] + "'");
      return;
    }
    const Entity& ent = l.entity;
    if (ent.kind == EntityKind::function || ent.kind == EntityKind::pair) {
      return user_call(e, c, ent);
    }
    if (ent.kind == EntityKind::symbol) {
      ctx_.error(c.callee_range,
                 "'" + c.callee + "' is a " + kind_word(sym(ent.index)) + ", not a function");
      return;
    }
    if (ent.kind == EntityKind::module || ent.kind == EntityKind::particle_set) {
      ctx_.error(c.callee_range, "'" + c.callee + "' is not a function");
      return;
    }
    if (auto dot = c.callee.find('.'); dot != std::string::npos) {
      const std::string mod = c.callee.substr(0, dot), member = c.callee.substr(dot + 1);
      if (const int u = used_module(ctx_, m_, mod); u >= 0) {
        std::vector<std::string> candidates;
        for (const auto& [n, en] : ctx_.scope(u).names)
          if (en.kind == EntityKind::function || en.kind == EntityKind::pair)
            candidates.push_back(n);
        ctx_.error(c.callee_range, "module '" + mod + "' has no function or pair '" + member + "'" +
                                       did_you_mean(member, candidates));
        return;
      }
    }
    unknown(c.callee_range, c.callee, true);
  }

  void builtin_call(ast::Expr& e, ast::Call& c) {
    const int n = static_cast<int>(c.args.size());
    const Builtin* b = find_builtin(c.callee, n);
    if (!b) {
      ctx_.error(e.range, c.callee + "() " + std::string(builtin_arity_text(c.callee)) + ", not " +
                              std::to_string(n));
      return;
    }
    c.kind = b->reduction ? ast::CallKind::reduction : ast::CallKind::builtin;
    c.builtin = std::string(b->name);
  }

  void user_call(ast::Expr& e, ast::Call& c, const Entity& ent) {
    const bool is_pair = ent.kind == EntityKind::pair;
    const auto& params = is_pair
                             ? ctx_.program.pairs[static_cast<std::size_t>(ent.index)]->params
                             : ctx_.program.functions[static_cast<std::size_t>(ent.index)]->params;
    c.kind = is_pair ? ast::CallKind::pair : ast::CallKind::function;
    (is_pair ? ctx_.pair_used : ctx_.function_used)[static_cast<std::size_t>(ent.index)] = true;
    if (params.size() != c.args.size()) {
      const auto n = params.size();
      if (ctx_.error(e.range, "'" + c.callee + "' takes " + std::to_string(n) +
                                  (n == 1 ? " argument" : " arguments") + ", not " +
                                  std::to_string(c.args.size())))
        ctx_.note(ent.decl, "'" + c.callee + "' is declared here");
      return;
    }
    c.target = ent.index;
  }

  Context& ctx_;
  int m_ = 0;
  int init_ = -1;
  std::string part_;  ///< where hidden lets are being used, for messages
  std::vector<Local> locals_;
};

}  // namespace

void resolve(Context& ctx) {
  Resolver r(ctx);
  for (const auto& s : collect_sites(ctx)) r.site(s);
  for (int k = 0; k < static_cast<int>(ctx.program.functions.size()); ++k) r.fn(k);
  for (int k = 0; k < static_cast<int>(ctx.program.pairs.size()); ++k) r.pair(k);
}

}  // namespace naut::sema
