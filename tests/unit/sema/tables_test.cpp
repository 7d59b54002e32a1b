#include <gtest/gtest.h>

#include "sema/builtins.hpp"
#include "sema/kernels.hpp"
#include "sema/lookup.hpp"

namespace naut::sema {

TEST(Kernels, FamilyNamesTakeTheCaseDimensionUnlessSuffixed) {
  auto k = find_kernel("cubic", 2);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->family, KernelFamily::cubic);
  EXPECT_EQ(k->dim, 2);
  k = find_kernel("wendland_c4_3d", 1);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->family, KernelFamily::wendland_c4);
  EXPECT_EQ(k->dim, 3);
  EXPECT_FALSE(find_kernel("cubic_4d", 2));
  EXPECT_FALSE(find_kernel("cubicx", 2));
}

TEST(Kernels, OriginalNamesEncodeFamilyAndDimension) {
  const std::pair<const char*, KernelInfo> cases[] = {
      {"Wp22210", {KernelFamily::quadratic, 1}},   {"Wp32220", {KernelFamily::cubic, 2}},
      {"Wp52230", {KernelFamily::wendland_c2, 3}}, {"We21010", {KernelFamily::gaussian, 1}},
      {"Wp01120", {KernelFamily::tophat, 2}},      {"Wp11130", {KernelFamily::cone, 3}},
  };
  for (const auto& [name, info] : cases) {
    auto k = find_kernel(name, 3);
    ASSERT_TRUE(k) << name;
    EXPECT_EQ(*k, info) << name;
  }
  EXPECT_FALSE(find_kernel("Wp32240", 3));
  EXPECT_FALSE(find_kernel("Wp32221", 3));
}

TEST(Kernels, IdsRoundTrip) {
  for (int f = 0; f < 8; ++f)
    for (int d = 1; d <= 3; ++d) {
      KernelInfo k{static_cast<KernelFamily>(f), d};
      EXPECT_EQ(kernel_id(k), f * 4 + d);
      EXPECT_EQ(kernel_from_id(kernel_id(k)), k);
    }
  EXPECT_FALSE(kernel_from_id(4));
  EXPECT_FALSE(kernel_from_id(40));
  EXPECT_EQ(family_name(KernelFamily::wendland_c2), "wendland_c2");
  EXPECT_EQ(kernel_names().size(), 8u * 4 + 6 * 3);
}

TEST(Kernels, ValuesComeFromTheRuntimeFormulas) {
  // cubic spline in 1-D at d = 0: C/h = (2/3) / 0.5 with R = 1.
  EXPECT_NEAR(kernel_value({KernelFamily::cubic, 1}, 0, 1), 4.0 / 3.0, 1e-12);
  EXPECT_EQ(kernel_value({KernelFamily::cubic, 3}, 1, 1), 0.0);
  EXPECT_LT(kernel_derivative({KernelFamily::wendland_c2, 2}, 0.5, 1), 0.0);
}

TEST(Builtins, TableHasCanonicalNamesAndArities) {
  ASSERT_TRUE(find_builtin("dot", 2));
  EXPECT_EQ(find_builtin("dot", 2)->rule, BuiltinRule::dot);
  EXPECT_FALSE(find_builtin("dot", 3));
  ASSERT_TRUE(find_builtin("max", 1));
  EXPECT_TRUE(find_builtin("max", 1)->reduction);
  EXPECT_FALSE(find_builtin("max", 2)->reduction);
  EXPECT_TRUE(find_builtin("sum", 1)->reduction);
  EXPECT_EQ(find_builtin("identity", 0)->rule, BuiltinRule::identity);
  EXPECT_TRUE(is_builtin_function("verlet_v"));
  EXPECT_FALSE(is_builtin_function("magnitude"));
  EXPECT_TRUE(is_integrator("corrector"));
  EXPECT_TRUE(is_integrator("verlet_r"));
  EXPECT_FALSE(is_integrator("rand"));
  EXPECT_EQ(builtin_arity_text("max"), "takes 1 argument (a reduction) or 2 arguments");
}

TEST(Suggest, EditDistanceCountsTranspositionsOnce) {
  EXPECT_EQ(edit_distance("abc", "abc"), 0);
  EXPECT_EQ(edit_distance("vel", "vle"), 1);
  EXPECT_EQ(edit_distance("mass", "mas"), 1);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(Suggest, DidYouMeanPicksTheClosestWithinALimit) {
  const std::vector<std::string> names = {"velocity", "mass", "rho", "v"};
  EXPECT_EQ(did_you_mean("velocty", names), "; did you mean 'velocity'?");
  EXPECT_EQ(did_you_mean("mas", names), "; did you mean 'mass'?");
  EXPECT_EQ(did_you_mean("pressure", names), "");
  EXPECT_EQ(did_you_mean("x", names), "");  // one letter away from 'v', but that is all of it
}

}  // namespace naut::sema
