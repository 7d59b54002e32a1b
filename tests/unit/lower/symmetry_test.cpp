// The parity proof of pair summands (lower/symmetry.hpp) on inline cases: each snippet declares
// pairs, calls them in a step and checks which the proof finds symmetric, antisymmetric or not
// provable (then the pass keeps the full loop).
#include "lower/symmetry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lower/lower.hpp"
#include "sema_test_util.hpp"

namespace naut {
namespace {

using lower::Parity;

const char* const fields =
    "const G = 1\nconst eps = 0.1\nfield m = 1\nfield p = 1\nfield rho = 1\n"
    "field v : vector = 0\nfield a : vector = 0\nfield phi = 0\n";

/// The parity of the summand of the pair called in `step_body` (one pair call).
Parity parity_of(const std::string& pairs, const std::string& step_body) {
  auto a = test::analyze_text(
      test::case_3d(std::string(fields) + pairs + "step {\n" + step_body + "\n}\n"));
  EXPECT_TRUE(a->ok) << a->render();
  if (!a->ok || a->program.pair_instances.size() != 1) {
    ADD_FAILURE() << "want one pair instance";
    return Parity::unknown;
  }
  return lower::pair_parity(a->program, a->program.pair_instances[0]);
}

TEST(PairParity, GravityIsAntisymmetric) {
  EXPECT_EQ(
      parity_of("pair nbody(m, G) : vector within all { sum G * m[i] * m[j] * n_ij / d_ij^2 }\n",
                "a = nbody(m, G) / m"),
      Parity::antisymmetric);
  EXPECT_EQ(parity_of("pair soft(m, G, eps) : vector within all {\n"
                      "  sum G * m[i] * m[j] * r_ij / (d_ij^2 + eps^2)^1.5\n}\n",
                      "a = soft(m, G, eps) / m"),
            Parity::antisymmetric);
}

TEST(PairParity, PotentialIsSymmetric) {
  EXPECT_EQ(parity_of("pair pot(m, G) : scalar within all { sum -G * m[i] * m[j] / d_ij }\n",
                      "phi = pot(m, G)"),
            Parity::symmetric);
  EXPECT_EQ(parity_of("pair pot(m, G, eps) : scalar within all {\n"
                      "  sum -G * m[i] * m[j] / sqrt(d_ij^2 + eps^2)\n}\n",
                      "phi = pot(m, G, eps)"),
            Parity::symmetric);
}

TEST(PairParity, OneSidedMassIsNotProvable) {
  EXPECT_EQ(parity_of("pair f(m) : vector within all { sum m[j] * r_ij }\n", "a = f(m)"),
            Parity::unknown);
  EXPECT_EQ(parity_of("pair f(m) : scalar within all { sum m[j] / d_ij }\n", "phi = f(m)"),
            Parity::unknown);
}

TEST(PairParity, DifferencesAreAntisymmetric) {
  EXPECT_EQ(parity_of("pair f(v) : vector within all { sum (v[i] - v[j]) }\n", "a = f(v)"),
            Parity::antisymmetric);
  EXPECT_EQ(parity_of("pair f(v) : vector within all { sum -v[j] + v[i] }\n", "a = f(v)"),
            Parity::antisymmetric);
  // (v_i - v_j) . r_ij is symmetric: two sign flips
  EXPECT_EQ(parity_of("pair f(v) : scalar within all { sum dot(v[i] - v[j], r_ij) / d_ij^2 }\n",
                      "phi = f(v)"),
            Parity::symmetric);
  // a sum of a symmetric and an antisymmetric part is neither
  EXPECT_EQ(parity_of("pair f(v) : vector within all { sum v[i] - v[j] + r_ij / d_ij + v[i] }\n",
                      "a = f(v)"),
            Parity::unknown);
}

TEST(PairParity, SphPressureTermTimesASymmetricFactor) {
  const std::string pair =
      "pair f(p, rho, m) : vector within all {\n"
      "  sum m[i] * m[j] * (p[i] / rho[i]^2 + p[j] / rho[j]^2) * r_ij * exp(-d_ij^2)\n}\n";
  EXPECT_EQ(parity_of(pair, "a = f(p, rho, m)"), Parity::antisymmetric);
  const std::string lets =
      "pair g(p, rho) : vector within all {\n"
      "  let w = exp(-d_ij^2) / d_ij\n"
      "  let pp = p[i] / rho[i]^2 + p[j] / rho[j]^2\n"
      "  sum -pp * w * n_ij\n}\n";
  EXPECT_EQ(parity_of(lets, "a = g(p, rho)"), Parity::antisymmetric);
  const std::string lopsided =
      "pair h(p, rho) : vector within all { sum (p[i] / rho[i]^2 + p[j] / rho[i]^2) * r_ij }\n";
  EXPECT_EQ(parity_of(lopsided, "a = h(p, rho)"), Parity::unknown);
}

TEST(PairParity, FunctionsMoveSignsOnlyWhereTheyMay) {
  EXPECT_EQ(parity_of("pair f(v) : scalar within all { sum norm(v[i] - v[j]) }\n", "phi = f(v)"),
            Parity::symmetric);
  EXPECT_EQ(
      parity_of("pair f(v) : scalar within all { sum sin(dot(v[j] - v[i], e_x)) }\n", "phi = f(v)"),
      Parity::antisymmetric);
  // exp is neither odd nor even: exp(-x) is not ±exp(x)
  EXPECT_EQ(
      parity_of("pair f(v) : scalar within all { sum exp(dot(v[j] - v[i], e_x)) }\n", "phi = f(v)"),
      Parity::unknown);
  // odd and even powers
  EXPECT_EQ(parity_of("pair f(p) : scalar within all { sum (p[i] - p[j])^3 }\n", "phi = f(p)"),
            Parity::antisymmetric);
  EXPECT_EQ(parity_of("pair f(p) : scalar within all { sum (p[i] - p[j])^2 }\n", "phi = f(p)"),
            Parity::symmetric);
  EXPECT_EQ(parity_of("pair f(p) : scalar within all { sum (p[i] - p[j])^1.5 }\n", "phi = f(p)"),
            Parity::unknown);
  // any function of a symmetric argument is symmetric; of an antisymmetric one, unknown
  EXPECT_EQ(parity_of("pair f(p) : scalar within all { sum exp(-d_ij^2) * log(p[i] * p[j]) }\n",
                      "phi = f(p)"),
            Parity::symmetric);
  EXPECT_EQ(parity_of("pair f(p) : scalar within all { sum exp(p[i] - p[j]) }\n", "phi = f(p)"),
            Parity::unknown);
}

TEST(PairParity, ConditionsMustBeSymmetric) {
  EXPECT_EQ(
      parity_of("pair f(m) : vector within all { sum d_ij < 2 ? m[i] * m[j] * r_ij : 0 * r_ij }\n",
                "a = f(m)"),
      Parity::antisymmetric);
  EXPECT_EQ(
      parity_of("pair f(m) : vector within all { sum m[i] < m[j] ? r_ij : -r_ij }\n", "a = f(m)"),
      Parity::unknown);
}

std::unique_ptr<test::Analysis> gravity_case(const std::string& step,
                                             const std::string& pairs = "") {
  std::ifstream in(GRAVITY_NTL);
  std::stringstream lib;
  lib << in.rdbuf();
  EXPECT_FALSE(lib.str().empty()) << GRAVITY_NTL;
  auto a = test::analyze_text(
      test::case_3d("use gravity\n" + std::string(fields) + pairs + "step {\n" + step + "\n}\n"),
      {{"gravity", lib.str()}});
  EXPECT_TRUE(a->ok) << a->render();
  return a;
}

TEST(HalfLoop, TheLibraryGravityPassesAreProved) {
  auto a = gravity_case(
      "a = gravity.nbody(m, G) / m + gravity.nbody_soft(m, G, eps) / m\n"
      "phi = gravity.potential(m, G) + gravity.potential_soft(m, G, eps)");
  ASSERT_TRUE(a->ok);
  ASSERT_EQ(a->program.pair_instances.size(), 4u);
  const Parity want[] = {Parity::antisymmetric, Parity::antisymmetric, Parity::symmetric,
                         Parity::symmetric};
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(lower::pair_parity(a->program, a->program.pair_instances[k]), want[k]) << k;
  Diagnostics diags(a->sources);
  const lower::LoopProgram lp = lower_program(a->program, diags);
  int half = 0;
  for (const auto& st : lp.stages)
    if (const auto* l = std::get_if<lower::Loop>(&st); l && l->kind == lower::LoopKind::all_pairs) {
      EXPECT_EQ(lower::half_loop_parities(a->program, *l).size(), l->sums.size());
      ++half;
    }
  EXPECT_EQ(half, 1);  // one fused all-pairs pass
}

/// The all-pairs loops of the lowered case and their half-loop parities.
std::vector<std::size_t> half_sizes(const test::Analysis& a) {
  Diagnostics diags(a.sources);
  const lower::LoopProgram lp = lower_program(a.program, diags);
  std::vector<std::size_t> out;
  for (const auto& st : lp.stages)
    if (const auto* l = std::get_if<lower::Loop>(&st); l && l->kind == lower::LoopKind::all_pairs)
      out.push_back(lower::half_loop_parities(a.program, *l).size());
  return out;
}

TEST(HalfLoop, OneUnprovableSumKeepsTheFullLoop) {
  auto a = gravity_case("a = gravity.nbody(m, G) / m + f(m)",
                        "pair f(m) : vector within all { sum m[j] * r_ij }\n");
  ASSERT_TRUE(a->ok);
  EXPECT_EQ(half_sizes(*a), std::vector<std::size_t>{0});  // fused into one pass: all or none
  auto b =
      gravity_case("a = gravity.nbody(m, G) / m + f(m)",
                   "pair f(m) : vector within all including self { sum m[i] * m[j] * r_ij }\n");
  ASSERT_TRUE(b->ok);
  for (std::size_t n : half_sizes(*b)) EXPECT_EQ(n, 0u);  // `including self`: not a pair set
}

/// The neighbour loops of a lowered case and their half parities.
std::vector<std::size_t> half_cells_sizes(const test::Analysis& a) {
  Diagnostics diags(a.sources);
  const lower::LoopProgram lp = lower_program(a.program, diags);
  std::vector<std::size_t> out;
  for (const auto& st : lp.stages)
    if (const auto* l = std::get_if<lower::Loop>(&st); l && l->kind == lower::LoopKind::cells)
      out.push_back(lower::half_cells_splits(a.program, *l).size());
  return out;
}

std::unique_ptr<test::Analysis> dem_case(const std::string& decls, const std::string& step) {
  std::ifstream in(DEM_NTL);
  std::stringstream lib;
  lib << in.rdbuf();
  EXPECT_FALSE(lib.str().empty()) << DEM_NTL;
  auto a =
      test::analyze_text(test::case_3d("use dem\n" + std::string(fields) + decls +
                                       "field om : vector = 0\n" + "step {\n" + step + "\n}\n"),
                         {{"dem", lib.str()}});
  EXPECT_TRUE(a->ok) << a->render();
  return a;
}

TEST(HalfCells, TheDemContactOfEqualSpheresIsProved) {
  auto a = dem_case("const R = 0.01\nfield M : vector = 0\n",
                    "a = dem.hertz_e(v, om, R, m, 1e6, 0.3, 0.5, 0.5)\n"
                    "M = dem.torque_e(v, om, R, m, 1e6, 0.3, 0.5, 0.5)");
  ASSERT_TRUE(a->ok);
  ASSERT_EQ(a->program.pair_instances.size(), 2u);
  EXPECT_EQ(lower::pair_parity(a->program, a->program.pair_instances[0]), Parity::antisymmetric);
  EXPECT_EQ(lower::pair_parity(a->program, a->program.pair_instances[1]), Parity::symmetric);
  EXPECT_EQ(half_cells_sizes(*a), std::vector<std::size_t>{2});  // one pass, both sums
}

TEST(HalfCells, UnequalSpheresProveTheForceButNotTheTorque) {
  // R[i] + R[j] is a symmetric radius; the torque's lever (R[i] - delta/2) is not symmetric
  auto a = dem_case("field R = 0.01 + 0.001 * rand(0, 1)\nfield M : vector = 0\n",
                    "a = dem.hertz_e(v, om, R, m, 1e6, 0.3, 0.5, 0.5)\n"
                    "M = dem.torque_e(v, om, R, m, 1e6, 0.3, 0.5, 0.5)");
  ASSERT_TRUE(a->ok);
  EXPECT_EQ(lower::pair_parity(a->program, a->program.pair_instances[0]), Parity::antisymmetric);
  EXPECT_EQ(lower::pair_parity(a->program, a->program.pair_instances[1]), Parity::unknown);
  EXPECT_EQ(half_cells_sizes(*a), std::vector<std::size_t>{0});  // fused: all or none
  auto b = dem_case("field R = 0.01 + 0.001 * rand(0, 1)\n",
                    "a = dem.hertz_e(v, om, R, m, 1e6, 0.3, 0.5, 0.5)");
  ASSERT_TRUE(b->ok);
  EXPECT_EQ(half_cells_sizes(*b), std::vector<std::size_t>{1});
}

TEST(HalfCells, OneSidedRadiiKeepTheFullLoopGuardsDoNot) {
  const std::string f =
      "pair f(m) : vector within 0.5 * (m[i] + m[j]) { sum m[i] * m[j] * r_ij }\n"
      "pair g(m) : vector within 0.5 * m[i] { sum m[i] * m[j] * r_ij }\n";
  auto a = dem_case(f, "a = f(m)");
  ASSERT_TRUE(a->ok);
  EXPECT_EQ(half_cells_sizes(*a), std::vector<std::size_t>{1});
  auto b = dem_case(f, "a = g(m)");
  ASSERT_TRUE(b->ok);
  EXPECT_EQ(half_cells_sizes(*b), std::vector<std::size_t>{0});  // not the same from j
  auto c = dem_case(f, "a = f(m) where gid == 0");  // needed only where gid == 0: still half
  ASSERT_TRUE(c->ok);
  EXPECT_EQ(half_cells_sizes(*c), std::vector<std::size_t>{1});
}

/// The splits of the only neighbour loop of a case.
std::vector<lower::PairSplit> splits_of(const test::Analysis& a) {
  Diagnostics diags(a.sources);
  const lower::LoopProgram lp = lower_program(a.program, diags);
  for (const auto& st : lp.stages)
    if (const auto* l = std::get_if<lower::Loop>(&st); l && l->kind == lower::LoopKind::cells)
      return lower::half_cells_splits(a.program, *l);
  ADD_FAILURE() << "no neighbour loop";
  return {};
}

TEST(HalfCells, OneSidedFactorsSplitOffARestThatIsProved) {
  const std::string f =
      "pair g(p, rho, m) : vector within 0.1 {\n"
      "  sum rho[i] * m[j] * (p[i] / rho[i]^2 + p[j] / rho[j]^2) * r_ij\n}\n"
      "pair x(m, rho, v) : vector within 0.1 { sum m[j] / rho[j] * (v[j] - v[i]) / d_ij }\n"
      "pair c(m, rho, v) within 0.1 { sum m[j] * (1 / rho[i]) * dot(v[j] - v[i], r_ij) }\n"
      "pair lop(m) within 0.1 { sum (m[j] + 2 * m[i]) * d_ij }\n";
  auto a = dem_case(f, "a = g(p, rho, m) + x(m, rho, v)\nphi = c(m, rho, v)");
  ASSERT_TRUE(a->ok);
  const auto s = splits_of(*a);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].parity, Parity::antisymmetric);  // rho[i] and m[j] off
  EXPECT_EQ(s[0].factors.size(), 2u);
  EXPECT_EQ(s[1].parity, Parity::antisymmetric);  // m[j] / rho[j] off, as one factor
  EXPECT_EQ(s[1].factors.size(), 1u);
  EXPECT_EQ(s[2].parity, Parity::symmetric);  // m[j] and 1 / rho[i] off
  EXPECT_EQ(s[2].factors.size(), 2u);
  auto b = dem_case(f, "phi = lop(m)");  // a sum of both ends is no product
  ASSERT_TRUE(b->ok);
  EXPECT_TRUE(splits_of(*b).empty());
}

}  // namespace
}  // namespace naut
