#include "sema/passes/declare.hpp"

#include <cmath>
#include <numbers>

#include "sema/builtins.hpp"
#include "sema/kernels.hpp"
#include "sema/passes/structure.hpp"

namespace naut::sema {

namespace {

using ast::SymbolKind;

ast::ConstValue const_value(Type t, std::initializer_list<double> v) {
  ast::ConstValue c;
  c.type = t;
  std::size_t k = 0;
  for (double x : v) c.v[k++] = x;
  return c;
}

int add_builtin(Context& ctx, const std::string& name, Type type,
                std::optional<ast::ConstValue> value = std::nullopt) {
  ast::Symbol s;
  s.name = name;
  s.kind = SymbolKind::builtin;
  s.type = type;
  s.value = value;
  const int k = ctx.add_symbol(std::move(s), -1, -1);
  ctx.info[static_cast<std::size_t>(k)].state = SymbolInfo::State::typed;
  ctx.info[static_cast<std::size_t>(k)].fold_done = true;
  ctx.builtins[name] = k;
  return k;
}

void declare_builtins(Context& ctx) {
  const int d = ctx.dim;
  const auto pp = Locality::per_particle;
  add_builtin(ctx, "r", Type::vector(d, pp));
  add_builtin(ctx, "id", Type::scalar(pp));
  add_builtin(ctx, "gid", Type::scalar(pp));
  add_builtin(ctx, "t", Type::scalar(Locality::global));
  add_builtin(ctx, "pi", Type::scalar(), const_value(Type::scalar(), {std::numbers::pi}));
  const char* units[] = {"e_x", "e_y", "e_z"};
  for (int k = 0; k < 3; ++k) {
    ast::ConstValue v = const_value(Type::vector(d), {});
    if (k < d) v.v[static_cast<std::size_t>(k)] = 1;
    add_builtin(ctx, units[k], Type::vector(d), v);
  }
  add_builtin(ctx, "r_ij", Type::vector(d, Locality::pair));
  add_builtin(ctx, "d_ij", Type::scalar(Locality::pair));
  add_builtin(ctx, "n_ij", Type::vector(d, Locality::pair));
}

class Declarer {
 public:
  Declarer(Context& ctx, int m) : ctx_(ctx), m_(m) {}

  void run() {
    for (const auto& item : ctx_.program.modules[static_cast<std::size_t>(m_)].items) {
      if (m_ != 0 && !allowed_in_module(item)) continue;
      std::visit([&](const auto& n) { declare(n); }, item.node);
    }
  }

 private:
  template <class T>
  void declare(const T&) {}

  void declare(const ast::Use& u) {
    for (int k : ctx_.scope(m_).uses) {
      if (ctx_.scope(k).name != u.module.name) continue;
      const auto& names = ctx_.scope(m_).names;
      auto it = names.find(u.module.name);
      if (it != names.end() && it->second.kind == EntityKind::module && it->second.index == k)
        return;  // a repeated `use` (load_modules warned)
      if (is_free(u.module)) add_name(u.module, {EntityKind::module, k, u.module.range});
      return;
    }
  }

  void declare(const ast::GlobalDecl& g) {
    static const SymbolKind kinds[] = {SymbolKind::const_, SymbolKind::param, SymbolKind::var};
    static const Locality locs[] = {Locality::constant, Locality::param, Locality::global};
    for (const auto& b : g.items) {
      const auto kind = kinds[static_cast<int>(g.kind)];
      if (b.name.name == "dt" && m_ == 0 && kind != SymbolKind::var) {
        ctx_.error(b.name.range, "'dt' is the time step; declare it with 'var dt = …'");
        continue;
      }
      ast::Symbol s;
      s.kind = kind;
      s.type.locality = locs[static_cast<int>(g.kind)];
      s.init = b.value.get();
      add_symbol(b.name, std::move(s));
    }
  }

  void declare(const ast::FieldDecl& f) {
    if (f.name.name == "dt") {
      ctx_.error(f.name.range, "'dt' is the time step; declare it with 'var dt = …'");
      return;
    }
    ast::Symbol s;
    s.kind = SymbolKind::field;
    s.type.locality = Locality::per_particle;
    if (f.shape) {
      s.type.shape = *f.shape;
      if (*f.shape == Shape::vector || *f.shape == Shape::matrix)
        s.type.dim = static_cast<std::uint8_t>(ctx_.dim);
    }
    s.init = f.init.get();
    s.antisymmetric = f.antisymmetric;
    add_symbol(f.name, std::move(s));
  }

  void declare(const ast::FnDecl& f) {
    if (!check_name(f.name) || !is_free(f.name)) return;
    ctx_.program.functions.push_back(&f);
    ctx_.function_module.push_back(m_);
    ctx_.function_used.push_back(false);
    const int k = static_cast<int>(ctx_.program.functions.size()) - 1;
    add_name(f.name, {EntityKind::function, k, f.name.range});
  }

  void declare(const ast::PairDecl& p) {
    if (!check_name(p.name) || !is_free(p.name)) return;
    ctx_.program.pairs.push_back(&p);
    ctx_.pair_module.push_back(m_);
    ctx_.pair_used.push_back(false);
    const int k = static_cast<int>(ctx_.program.pairs.size()) - 1;
    add_name(p.name, {EntityKind::pair, k, p.name.range});
  }

  void declare(const ast::ParticlesDecl& p) {
    if (!check_name(p.name) || !is_free(p.name)) return;
    add_name(p.name, {EntityKind::particle_set, sets_++, p.name.range});
  }

  void add_symbol(const ast::Ident& name, ast::Symbol s) {
    const bool is_dt = m_ == 0 && name.name == "dt";
    if (!is_dt && !check_name(name)) return;
    if (!is_free(name)) return;
    s.name = ctx_.scope(m_).qualify(name.name);
    s.decl = name.range;
    const int k = ctx_.add_symbol(std::move(s), m_, order_++);
    ctx_.scopes[static_cast<std::size_t>(m_)].names[name.name] = {EntityKind::symbol, k,
                                                                  name.range};
    if (is_dt) ctx_.builtins["dt"] = k;
  }

  void add_name(const ast::Ident& name, Entity e) {
    ctx_.scopes[static_cast<std::size_t>(m_)].names[name.name] = e;
  }

  bool is_free(const ast::Ident& name) {
    const auto& names = ctx_.scope(m_).names;
    auto it = names.find(name.name);
    if (it == names.end()) return true;
    if (ctx_.error(name.range, "'" + name.name + "' is already declared"))
      ctx_.note(it->second.decl, "'" + name.name + "' was declared here");
    return false;
  }

  bool check_name(const ast::Ident& name) {
    const std::string& n = name.name;
    std::string why;
    if (n.rfind("__", 0) == 0)
      why = "names starting with '__' are reserved";
    else if (n == "time" || n == "dim" || n == "output_index") {
      // Still declared, so its uses do not cascade into "unknown name" errors.
      ctx_.error(name.range, "'" + n +
                                 "' is reserved (output files store the run's state under that "
                                 "name) and cannot be declared");
      return true;
    } else if (ctx_.builtins.count(n) || n == "dt")
      why = "'" + n + "' is a built-in name";
    else if (is_kernel_name(n))
      why = "'" + n + "' is a kernel name";
    else if (is_builtin_function(n))
      why = "'" + n + "' is a built-in function";
    if (why.empty()) return true;
    ctx_.error(name.range, why + " and cannot be declared");
    return false;
  }

  Context& ctx_;
  int m_;
  int order_ = 0;
  int sets_ = 0;
};

void declare_dt(Context& ctx) {
  if (ctx.builtins.count("dt")) return;
  ast::Symbol s;
  s.name = "dt";
  s.kind = SymbolKind::var;
  s.type = Type::scalar(Locality::global);
  s.value = const_value(Type::scalar(), {0.001});
  s.implicit = true;
  const int k = ctx.add_symbol(std::move(s), -1, -1);
  ctx.info[static_cast<std::size_t>(k)].state = SymbolInfo::State::typed;
  ctx.info[static_cast<std::size_t>(k)].fold_done = true;
  ctx.builtins["dt"] = k;
}

}  // namespace

void declare(Context& ctx) {
  declare_builtins(ctx);
  const int n = static_cast<int>(ctx.program.modules.size());
  for (int m = 1; m < n; ++m) Declarer(ctx, m).run();
  Declarer(ctx, 0).run();
  declare_dt(ctx);
}

}  // namespace naut::sema
