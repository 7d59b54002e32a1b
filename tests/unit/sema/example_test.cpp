// Whole cases: the docs/language.md example (with a local pair) and the Program invariants.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sema_test_util.hpp"

namespace naut::test {

namespace {
std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kDamper =
    std::string(NAUT_SOURCE_DIR) + "/tests/golden/diag/ok_particle_damper.ntl";
}  // namespace

TEST(Example, TheLanguageReferenceCaseAnalysesCleanly) {
  auto a = analyze_text(read(kDamper));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(a->render().empty()) << a->render();
  EXPECT_EQ(a->program.dimensions, 3);
  ASSERT_EQ(a->program.pair_instances.size(), 1u);
  EXPECT_EQ(a->program.pair_instances[0].result, Type::vector(3, Locality::per_particle));
  EXPECT_EQ(a->program.pair_instances[0].within_kind, ast::WithinKind::expr);
  EXPECT_EQ(a->symbol("A").type, Type::scalar(Locality::global));
  EXPECT_DOUBLE_EQ(a->symbol("mu").value->scalar(), 0.1);
}

TEST(Example, EveryEvaluatedExpressionHasAKnownType) {
  for (const char* name :
       {"ok_particle_damper", "ok_sph_fluid", "ok_matrices", "ok_one_dimensional"}) {
    auto a =
        analyze_text(read(std::string(NAUT_SOURCE_DIR) + "/tests/golden/diag/" + name + ".ntl"));
    ASSERT_TRUE(a->ok) << name << "\n" << a->render();
    int count = 0;
    for_each_evaluated(a->program, [&](const ast::Expr& e) {
      ++count;
      EXPECT_TRUE(e.type.known()) << name << ": " << show(e);
      if (auto* n = std::get_if<ast::NameRef>(&e.node)) {
        EXPECT_GE(n->symbol, 0) << name << ": " << n->name;
      }
      if (auto* p = std::get_if<ast::PairRef>(&e.node)) {
        EXPECT_GE(p->symbol, 0) << name << ": " << p->name;
      }
      if (auto* c = std::get_if<ast::Call>(&e.node)) {
        EXPECT_NE(c->kind, ast::CallKind::unresolved) << name;
        if (c->kind == ast::CallKind::function) {
          EXPECT_TRUE(c->expansion) << name;
        }
        if (c->kind == ast::CallKind::pair) {
          EXPECT_GE(c->instance, 0) << name;
        }
        if (c->kind == ast::CallKind::builtin || c->kind == ast::CallKind::reduction) {
          EXPECT_FALSE(c->builtin.empty()) << name;
        }
      }
    });
    EXPECT_GT(count, 20) << name;
    for (const auto& s : a->program.symbols) {
      if (s.kind == ast::SymbolKind::const_) {
        EXPECT_TRUE(s.value) << name << ": " << s.name;
      }
    }
  }
}

TEST(Example, PairInstancesHoldOnlyResolvedLeaves) {
  auto a = analyze_text(read(std::string(NAUT_SOURCE_DIR) + "/tests/golden/diag/ok_sph_fluid.ntl"));
  ASSERT_TRUE(a->ok) << a->render();
  for (const auto& inst : a->program.pair_instances) {
    std::function<void(const ast::Expr&, bool)> check = [&](const ast::Expr& e, bool in_sum) {
      if (auto* n = std::get_if<ast::NameRef>(&e.node)) {
        const auto& s = a->program.symbols[static_cast<std::size_t>(n->symbol)];
        // Inside the neighbour sum no per-particle value is a plain name: it is X[i] or X[j].
        if (in_sum) {
          EXPECT_NE(s.type.locality, Locality::per_particle) << s.name;
        }
      }
      std::visit(
          [&](const auto& node) {
            using N = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<N, ast::Binary>) {
              check(*node.lhs, in_sum);
              check(*node.rhs, in_sum);
            }
          },
          e.node);
    };
    if (inst.sum) check(*inst.sum, true);
    for (const auto& l : inst.lets) check(*l.value, true);
  }
}

}  // namespace naut::test
