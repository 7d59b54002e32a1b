#include "sema_test_util.hpp"

#include <atomic>
#include <cassert>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "parse/parse.hpp"

namespace naut::test {

std::vector<std::string> Analysis::messages(Severity s) const {
  std::vector<std::string> out;
  for (const auto& d : diags->all())
    if (d.severity == s) out.push_back(d.message);
  return out;
}

const ast::Symbol& Analysis::symbol(const std::string& name) const {
  const int k = program.find(name);
  assert(k >= 0 && "test: no such symbol");
  return program.symbols[static_cast<std::size_t>(k)];
}

const ast::Expr& Analysis::rhs(std::size_t k) const {
  return *program.step->equations.at(k).rhs;
}

std::unique_ptr<Analysis> analyze_text(
    const std::string& text, const std::vector<std::pair<std::string, std::string>>& modules) {
  static std::atomic<int> counter{0};
  auto a = std::make_unique<Analysis>();
  a->diags = std::make_unique<Diagnostics>(a->sources);
  SemaOptions opts;
  if (!modules.empty()) {
    auto dir = std::filesystem::temp_directory_path() /
               ("naut_sema_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    for (const auto& [name, body] : modules) std::ofstream(dir / (name + ".ntl")) << body;
    opts.case_dir = dir.string();
  }
  const auto file = a->sources.add("case.ntl", text);
  a->program.modules.push_back(parse_module(file, *a->diags));
  a->program.modules.back().name = "case";
  a->ok = analyze(a->program, a->sources, *a->diags, opts);
  if (!opts.case_dir.empty()) std::filesystem::remove_all(opts.case_dir);
  return a;
}

std::string case_2d(const std::string& body) {
  return "dimensions 2\n"
         "domain {\n  cell = 0.1\n  min = [0, 0]\n  max = [1, 1]\n  boundary = periodic\n}\n"
         "particles fluid = lattice(origin = [0, 0], size = [1, 1], spacing = 0.1)\n"
         "run until t >= 1\n" +
         body;
}

std::string case_3d(const std::string& body) {
  return "dimensions 3\n"
         "domain {\n  cell = 0.1\n  min = [0, 0, 0]\n  max = [1, 1, 1]\n  boundary = periodic\n}\n"
         "particles fluid = lattice(origin = [0, 0, 0], size = [1, 1, 1], spacing = 0.1)\n"
         "run until t >= 1\n" +
         body;
}

namespace {
std::string join(std::initializer_list<std::string> parts) {
  std::string out;
  for (const auto& p : parts) out.append(p);
  return out;
}
}  // namespace

std::string show(const ast::Expr& e) {
  using namespace ast;
  return std::visit(
      [&](const auto& n) -> std::string {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, NumberLit>) {
          return n.spelling.empty() ? std::to_string(n.value) : n.spelling;
        } else if constexpr (std::is_same_v<N, BoolLit>) {
          return n.value ? "true" : "false";
        } else if constexpr (std::is_same_v<N, NameRef>) {
          return n.name;
        } else if constexpr (std::is_same_v<N, PairRef>) {
          return n.name + (n.side == Side::i ? "[i]" : "[j]");
        } else if constexpr (std::is_same_v<N, Member>) {
          return show(*n.base) + "." + n.member;
        } else if constexpr (std::is_same_v<N, Unary>) {
          return join({n.op == UnaryOp::neg ? "-" : "not ", show(*n.operand)});
        } else if constexpr (std::is_same_v<N, Binary>) {
          static const char* ops[] = {
              "+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "!=", "and", "or"};
          return join(
              {"(", show(*n.lhs), " ", ops[static_cast<int>(n.op)], " ", show(*n.rhs), ")"});
        } else if constexpr (std::is_same_v<N, Conditional>) {
          return join(
              {"(", show(*n.cond), " ? ", show(*n.then_expr), " : ", show(*n.else_expr), ")"});
        } else if constexpr (std::is_same_v<N, Call>) {
          std::string s = n.callee + "(";
          for (std::size_t k = 0; k < n.args.size(); ++k) s += (k ? ", " : "") + show(*n.args[k]);
          s += ")";
          if (n.expansion) s += join({"{", show(*n.expansion), "}"});
          return s;
        } else {
          std::string s = "[";
          for (std::size_t k = 0; k < n.elems.size(); ++k) s += (k ? ", " : "") + show(*n.elems[k]);
          return s + "]";
        }
      },
      e.node);
}

namespace {
void visit_evaluated(const ast::Program& p, const ast::Expr& e,
                     const std::function<void(const ast::Expr&)>& f) {
  f(e);
  if (auto* c = std::get_if<ast::Call>(&e.node)) {
    if (c->kind == ast::CallKind::function) {
      if (c->expansion) visit_evaluated(p, *c->expansion, f);
      return;
    }
    if (c->kind == ast::CallKind::pair && c->instance >= 0) {
      const auto& inst = p.pair_instances[static_cast<std::size_t>(c->instance)];
      for (const auto& l : inst.lets) visit_evaluated(p, *l.value, f);
      for (const auto* part : {&inst.within, &inst.sum, &inst.plus})
        if (*part) visit_evaluated(p, **part, f);
    }
    for (const auto& a : c->args) visit_evaluated(p, *a, f);
    return;
  }
  std::visit(
      [&](const auto& n) {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, ast::Member>) visit_evaluated(p, *n.base, f);
        if constexpr (std::is_same_v<N, ast::Unary>) visit_evaluated(p, *n.operand, f);
        if constexpr (std::is_same_v<N, ast::Binary>) {
          visit_evaluated(p, *n.lhs, f);
          visit_evaluated(p, *n.rhs, f);
        }
        if constexpr (std::is_same_v<N, ast::Conditional>) {
          visit_evaluated(p, *n.cond, f);
          visit_evaluated(p, *n.then_expr, f);
          visit_evaluated(p, *n.else_expr, f);
        }
        if constexpr (std::is_same_v<N, ast::VectorLit>)
          for (const auto& x : n.elems) visit_evaluated(p, *x, f);
      },
      e.node);
}
}  // namespace

void for_each_evaluated(const ast::Program& p, const std::function<void(const ast::Expr&)>& f) {
  for (const auto& s : p.symbols)
    if (s.init) visit_evaluated(p, *s.init, f);
  if (p.step)
    for (const auto& eq : p.step->equations) {
      visit_evaluated(p, *eq.rhs, f);
      if (eq.where) visit_evaluated(p, *eq.where, f);
    }
  if (p.domain)
    for (const auto& e : p.domain->entries)
      if (e.key.name != "boundary") visit_evaluated(p, *e.value, f);
  for (const auto* ps : p.particle_sets) {
    for (const auto& a : ps->args) visit_evaluated(p, *a.value, f);
    if (ps->gid) visit_evaluated(p, *ps->gid, f);
  }
  if (p.run && p.run->value) visit_evaluated(p, *p.run->value, f);
  if (p.output && p.output->every) visit_evaluated(p, *p.output->every, f);
  if (p.seed && p.seed->value) visit_evaluated(p, *p.seed->value, f);
}

bool has(const std::vector<std::string>& haystack, const std::string& needle) {
  for (const auto& h : haystack)
    if (h.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace naut::test
