// load_modules and module scoping.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

TEST(Modules, LoadedTransitivelyInLoadOrder) {
  auto a =
      analyze_text(case_2d("use outer\nfield c = outer.k + inner.j\nstep {\n  c = c\n}\n"),
                   {{"outer", "use inner\nconst k = inner.j * 2\n"}, {"inner", "const j = 3\n"}});
  // `inner` is not used by the case itself, so `inner.j` is unknown there.
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "module 'inner' is not used here; add 'use inner'");
  ASSERT_EQ(a->program.modules.size(), 3u);
  EXPECT_EQ(a->program.modules[1].name, "outer");
  EXPECT_EQ(a->program.modules[2].name, "inner");
  EXPECT_GE(a->program.find("inner.j"), 0);
  EXPECT_DOUBLE_EQ(a->symbol("outer.k").value->scalar(), 6);
}

TEST(Modules, SymbolsAreReachableUnqualifiedWhenUnambiguous) {
  auto a = analyze_text(case_2d("use a\nuse b\nconst mine = 1\nfield c = x + y + a.z + b.z + mine\n"
                                "step {\n  c = c + z\n}\n"),
                        {{"a", "const x = 1\nconst z = 2\n"}, {"b", "const y = 1\nconst z = 3\n"}});
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "'z' is ambiguous: it may be 'a.z' or 'b.z'");
  EXPECT_EQ(a->symbol("a.x").kind, ast::SymbolKind::const_);
}

TEST(Modules, CaseNamesShadowModuleNames) {
  auto a = analyze_text(case_2d("use a\nconst x = 10\nfield c = x + a.x\nstep {\n  c = c\n}\n"),
                        {{"a", "const x = 1\n"}});
  ASSERT_TRUE(a->ok) << a->render();
  const auto& init = std::get<ast::Binary>(a->symbol("c").init->node);
  EXPECT_EQ(std::get<ast::NameRef>(init.lhs->node).symbol, a->program.find("x"));
  EXPECT_EQ(std::get<ast::NameRef>(init.rhs->node).symbol, a->program.find("a.x"));
  EXPECT_EQ(std::get<ast::NameRef>(init.rhs->node).name, "a.x");
}

TEST(Modules, UnknownModulesNameThePathsTried) {
  auto a = analyze_text(case_2d("use nothere\nfield c = 1\nstep {\n  c = c\n}\n"),
                        {{"other", "const k = 1\n"}});
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_TRUE(has(a->errors(), "cannot find module 'nothere' (looked for "));
  EXPECT_TRUE(has(a->errors(), "nothere.ntl)"));
}

TEST(Modules, CyclesAreReported) {
  auto a = analyze_text(case_2d("use a\nfield c = 1\nstep {\n  c = c\n}\n"),
                        {{"a", "use b\nconst x = 1\n"}, {"b", "use a\nconst y = 1\n"}});
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0],
            "modules use each other in a cycle: 'a', which uses 'b', which uses 'a' again");
}

TEST(Modules, ModulesHoldOnlyDefinitions) {
  auto a = analyze_text(case_2d("use a\nfield c = 1\nstep {\n  c = c\n}\n"),
                        {{"a", "const x = 1\nvar v = 1\nfield f = 0\n"}});
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 2u) << a->render();
  EXPECT_EQ(e[0],
            "a module may only contain use, const, param, fn and pair; 'var' belongs in the case");
  EXPECT_EQ(
      e[1],
      "a module may only contain use, const, param, fn and pair; 'field' belongs in the case");
  EXPECT_EQ(a->program.find("a.v"), -1);
}

TEST(Modules, ModulesDoNotSeeTheCase) {
  auto a = analyze_text(case_2d("use a\nfield m = 1\nstep {\n  m = a.f(m)\n}\n"),
                        {{"a", "fn f(x) = x * m\n"}});
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "unknown name 'm'");
}

TEST(Modules, RepeatedUseWarns) {
  auto a = analyze_text(case_2d("use a\nuse a\nfield c = a.x\nstep {\n  c = c\n}\n"),
                        {{"a", "const x = 1\n"}});
  EXPECT_TRUE(a->ok) << a->render();
  EXPECT_EQ(a->warnings(), std::vector<std::string>{"module 'a' is already used"});
}

}  // namespace naut::test
