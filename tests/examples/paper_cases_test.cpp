// The paper's three cases (examples/particle_damper, cahn_hilliard_sphere, evacuation) run to their
// end; each test computes the paper's qualitative result from the output files:
//   - particle damper (§5.1): the tank's oscillation amplitude in the last period of the 1 s run
//     is below half the amplitude in the first;
//   - evacuation (§5.3): every person has left the building (y <= 0) before t = 60 s, and the
//     form as printed in the paper (`--set as_printed=1`) takes 30–60 s;
//   - Cahn–Hilliard on a sphere (§5.2): the phases have separated by t = 150 s (mean |c| at
//     0.80 ± 0.03 and rising, total c conserved); mean |c| passes 0.8 by t = 240 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

/// Compiles examples/NAME (optimised) in the work directory WORK and runs it to its end into
/// NAME_out with ARGS; returns the output files in step order.
std::vector<fs::path> run_to_end(const std::string& name, const std::string& work,
                                 const std::string& args = "") {
  const fs::path dir = fresh_copy(name, work);
  if (!compile(dir, name + ".ntl", name)) return {};
  const Result r = shell(dir, "./" + name + " --quiet --threads 1 " + args);
  EXPECT_EQ(r.code, 0) << r.out;
  const auto summary = parse_summary(r.out);
  EXPECT_TRUE(summary.has_value()) << r.out;
  if (summary) std::cout << name << ": " << r.out;
  return outputs(dir / (name + "_out"));
}

/// Half the peak-to-peak of `z` over the samples with t in [t0, t1).
double amplitude(const std::vector<double>& t, const std::vector<double>& z, double t0, double t1) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9 && t[k] < t1 - 1e-9) lo = std::min(lo, z[k]), hi = std::max(hi, z[k]);
  return hi >= lo ? (hi - lo) / 2 : NAN;
}

TEST(PaperCases, DamperAmplitudeAfterOneSecondIsBelowHalfTheInitial) {
  const auto files = run_to_end("particle_damper", "end_damper");
  ASSERT_GE(files.size(), 100u);
  std::vector<double> t, z;
  for (const auto& f : files) {
    const auto s = read(f);
    t.push_back(s.time);
    z.push_back(global(s, "Z"));
  }
  ASSERT_NEAR(t.back(), 1.0, 1e-9) << "the run ends at 1 s";
  const double period = 0.1;  // the spring's 10 Hz
  const double first = amplitude(t, z, 0, period), last = amplitude(t, z, 1 - period, 1);
  std::cout << "tank amplitude: first period " << first * 1e3 << " mm, last period " << last * 1e3
            << " mm\n";
  EXPECT_GT(first, 0.04) << "the tank starts 5 cm from its rest point";
  EXPECT_LT(last, 0.5 * first);
}

/// The time at which the last person leaves the building (y <= 0), from the output files; NaN
/// when someone is still inside at the end. Checks the case's own count `inside` on the way.
double evacuation_time(const std::vector<fs::path>& files) {
  double empty_at = NAN;
  long at_start = -1;
  for (const auto& f : files) {
    const auto s = read(f);
    long inside = 0;
    for (std::size_t k = 0; k < s.n; ++k)
      if (s.gid[k] == 1 && s.r[k * static_cast<std::size_t>(s.dim) + 1] > 0) ++inside;
    EXPECT_EQ(global(s, "inside"), static_cast<double>(inside)) << "the case's own count, " << f;
    if (at_start < 0) at_start = inside;
    if (inside == 0 && std::isnan(empty_at)) empty_at = s.time;
  }
  EXPECT_EQ(at_start, 120) << "120 people start inside";
  return empty_at;
}

TEST(PaperCases, EvacuationIsCompleteBefore60Seconds) {
  const auto files = run_to_end("evacuation", "end_evacuation", "--format vtk-binary");
  ASSERT_GE(files.size(), 2u);
  const double empty_at = evacuation_time(files);
  ASSERT_FALSE(std::isnan(empty_at)) << "people are still inside at the end";
  std::cout << "building empty at t = " << empty_at << " s\n";
  EXPECT_GT(empty_at, 5.0);
  EXPECT_LT(empty_at, 60.0);
}

// The paper's form as printed (v = sfm(…): people walk at a third of their desired speed) is the
// README's explanation of the paper's "slightly more than 40 s": it must take clearly longer.
TEST(PaperCases, EvacuationAsPrintedTakesAboutAsLongAsThePaperReports) {
  const auto files =
      run_to_end("evacuation", "end_evacuation_printed", "--format vtk-binary --set as_printed=1");
  ASSERT_GE(files.size(), 2u);
  const double empty_at = evacuation_time(files);
  ASSERT_FALSE(std::isnan(empty_at)) << "people are still inside at the end";
  std::cout << "as printed: building empty at t = " << empty_at << " s\n";
  EXPECT_GT(empty_at, 30.0);
  EXPECT_LT(empty_at, 60.0);
}

/// Mean of |c| and of c over the particles of one output.
std::pair<double, double> mean_abs_and_mean_c(const nrt::io::Snapshot& s) {
  const nrt::io::Array* c = field(s, "c");
  if (c == nullptr || s.n == 0) return {NAN, NAN};
  double sum_abs = 0, sum = 0;
  for (double x : c->data) sum_abs += std::abs(x), sum += x;
  return {sum_abs / static_cast<double>(s.n), sum / static_cast<double>(s.n)};
}

// To the paper's end, 150 s: the phases have formed (mean |c| far above the 0.5 of the initial
// noise and still rising as the domains coarsen, c bounded near ±1) and the total of c is
// conserved. The paper's model puts mean |c| at 150 s at 0.7965 ± 0.0058 over 100 random initial
// fields (--seed 0 … 99: 0.778–0.812; the default seed, 0, gives 0.793), so the issue's "above
// 0.8" holds for 23 of the 100 (README, seeds.py, check_model.py). The band 0.77–0.83 is about 5
// standard deviations of that spread each way. (It is not a sharp check of the Laplacian's scale:
// scaled by 0.8 or 1.25 it gives 0.810 or 0.791; SphereOperators checks the scale to 2 %.) The
// next test shows 0.8 is passed as the coarsening goes on.
TEST(PaperCases, CahnHilliardPhasesSeparateByThePapersEnd) {
  const auto files = run_to_end("cahn_hilliard_sphere", "end_cahn_hilliard");
  ASSERT_GE(files.size(), 10u);
  const auto first = read(files.front()), middle = read(files[files.size() / 2]),
             last = read(files.back());
  ASSERT_EQ(last.n, 2758u);
  EXPECT_NEAR(last.time, 150.0, 1e-6);
  const auto [m0, c0] = mean_abs_and_mean_c(first);
  const auto [m_mid, c_mid] = mean_abs_and_mean_c(middle);
  const auto [m1, c1] = mean_abs_and_mean_c(last);
  std::cout << "mean |c|: " << m0 << " at t = 0, " << m_mid << " at t = " << middle.time << " s, "
            << m1 << " at t = " << last.time << " s\n";
  EXPECT_NEAR(m0, 0.5, 0.05) << "uniform noise in (-1, 1)";
  EXPECT_GT(m1, 0.77) << "separated into c = ±1 domains, coarsened as far as the paper's model";
  EXPECT_LT(m1, 0.83) << "coarsened faster than the paper's model";
  EXPECT_GT(m1, m_mid + 0.05) << "the domains coarsen";
  EXPECT_NEAR(c1, c0, 1e-9) << "the Cahn-Hilliard equation conserves the total of c";
  EXPECT_NEAR(c_mid, c0, 1e-9);
  const auto& c = field(last, "c")->data;
  EXPECT_LT(*std::max_element(c.begin(), c.end()), 1.1) << "bounded near the phases ±1";
  EXPECT_GT(*std::min_element(c.begin(), c.end()), -1.1);
}

// The same case run on to t = 240 s: mean |c| passes 0.8 (at about 171 s here; by 209 s for each
// of the 100 seeds of seeds.py, 0.823 ± 0.006 at 240 s) as the interface length keeps falling.
TEST(PaperCases, CahnHilliardMeanAbsCPasses08AsTheDomainsCoarsen) {
  const auto files = run_to_end("cahn_hilliard_sphere", "long_cahn_hilliard", "--end-time 240");
  ASSERT_GE(files.size(), 10u);
  const auto last = read(files.back());
  EXPECT_NEAR(last.time, 240.0, 1e-6);
  const double m = mean_abs_and_mean_c(last).first;
  std::cout << "mean |c| at t = " << last.time << " s: " << m << "\n";
  EXPECT_GT(m, 0.8);
}

}  // namespace
