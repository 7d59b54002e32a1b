// check_kinds: what equations may assign.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

TEST(Kinds, FieldsVarsRAndDtAreAssignable) {
  auto a =
      analyze_text(case_2d("field v : vector = 0\nvar A = 0\nstep {\n  v = v\n  A = A + 1\n  r = r "
                           "+ v * dt\n  dt = dt\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(a->symbol("v").written);
  EXPECT_TRUE(a->symbol("A").written);
  EXPECT_TRUE(a->symbol("r").written);
  EXPECT_TRUE(a->symbol("dt").written);
}

TEST(Kinds, ConstParamTimeAndIdsAreNot) {
  auto a = analyze_text(
      case_2d("const g = 1\nparam mu = 1\nfield c = 1\nstep {\n"
              "  g = 2\n  mu = 2\n  t = 0\n  id = 1\n  gid = 1\n  pi = 3\n  e_x = e_y\n"
              "  c = c + g + mu\n}\n"));
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 7u) << a->render();
  EXPECT_TRUE(has(e, "cannot assign to const 'g'"));
  EXPECT_TRUE(has(e, "cannot assign to param 'mu'"));
  EXPECT_TRUE(has(e, "cannot assign to 't': the runtime advances the time"));
  EXPECT_TRUE(has(e, "cannot assign to built-in 'id'"));
  EXPECT_TRUE(has(e, "cannot assign to built-in 'gid'"));
  EXPECT_TRUE(has(e, "cannot assign to built-in 'pi'"));
  EXPECT_TRUE(has(e, "cannot assign to built-in 'e_x'"));
  EXPECT_FALSE(a->symbol("g").written);
}

TEST(Kinds, UnknownLeftSidesGetSuggestions) {
  auto a = analyze_text(case_2d("field velocity : vector = 0\nstep {\n  velocit = velocity\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "unknown name 'velocit'; did you mean 'velocity'?");
}

TEST(Kinds, ModuleSymbolsAreNotAssignable) {
  auto a = analyze_text(case_2d("use lib\nfield c = 1\nstep {\n  k = 2\n  c = c * k\n}\n"),
                        {{"lib", "const k = 1\n"}});
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "cannot assign to 'lib.k': it is a const of module 'lib'");
}

TEST(Kinds, EquationNamesAreUnique) {
  auto a = analyze_text(case_2d("field c = 1\nstep {\n  one: c = c\n  one: c = 2 * c\n}\n"));
  ASSERT_EQ(a->errors().size(), 1u) << a->render();
  EXPECT_EQ(a->errors()[0], "two equations are named 'one'");
}

}  // namespace naut::test
