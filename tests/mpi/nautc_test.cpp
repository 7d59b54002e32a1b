// `nautc --mpi` end to end: four cases compiled by nautc twice from the same generated source (the
// serial flavour and, with --mpi, the MPI one), run serially and under mpiexec with 1, 2 and 4
// ranks (4 oversubscribed), their HDF5 outputs read back with the serial nrt::io reader. This test
// is not an MPI process itself.
//
// What is equal to what (runtime/mpi/README.md, "Determinism"):
//   - the same rank count twice: the same bits in the same row order (tolerance 0);
//   - 1, 2 and 4 ranks: the same bits (tolerance 0): owned particles are sorted by (cell, id), halo
//     cells are filled in their source cell's order and the global sums are exact, so every rank
//     count adds the same terms in the same order; the gravity ring pass adds each term to a
//     compensated (Neumaier) sum, whose result does not depend on the order the blocks arrive in
//     except in rare near-ties (observed: none here);
//   - MPI against the serial executable: equal to rounding, not to the bit, because summation order
//     differs: in a cell the serial list keeps the particles' history order and the MPI one sorts
//     by id, nrt::reduce_sum adds in chunks where the MPI sum is exact, and the serial all-pairs
//     loop adds plainly where the ring pass compensates. Each case states its tolerance (relative
//     to the largest magnitude of the quantity) and why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;
const std::string work = std::string(NAUT_BINARY_DIR) + "/tests/mpi/nautc_test";

struct CaseSpec {
  std::string name;     ///< the executable's name (and its .h5)
  std::string source;   ///< the .ntl
  std::string args;     ///< extra run flags
  double tolerance;     ///< MPI vs serial, relative to each column's largest magnitude
  std::size_t outputs;  ///< how many outputs the run writes
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `cmd` in `work`, stdout/stderr to work/log.{stdout,stderr}; returns the exit code.
int run(const std::string& cmd, const std::string& log) {
  const std::string full =
      "cd " + work + " && " + cmd + " > " + log + ".stdout 2> " + log + ".stderr";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// nautc CASE -o NAME (with --mpi: NAME_mpi); the cache lives under the build tree.
int build(const CaseSpec& c, bool mpi) {
  const std::string exe = c.name + (mpi ? "_mpi" : "_serial");
  return run("XDG_CACHE_HOME=" + work + "/cache " + NAUTC + " " + c.source + " -o " + exe +
                 (mpi ? " --mpi" : ""),
             "build_" + exe);
}

std::variant<nrt::io::Snapshot, nrt::io::Error> output(const std::string& dir,
                                                       const std::string& name, std::size_t k) {
  return nrt::io::read_snapshot(work + "/" + dir + "/" + name +
                                ".h5:" + nrt::io::step_name(static_cast<int>(k)));
}

/// The run's outputs, in order (stops at the first group that is not there).
std::vector<nrt::io::Snapshot> outputs(const std::string& dir, const std::string& name) {
  std::vector<nrt::io::Snapshot> all;
  for (std::size_t k = 0;; ++k) {
    auto got = output(dir, name, k);
    if (!std::holds_alternative<nrt::io::Snapshot>(got)) return all;
    all.push_back(std::move(std::get<nrt::io::Snapshot>(got)));
  }
}

/// Columns of one snapshot by particle id: r, gid, then every field (sorted by name), except
/// `skip` (the serial executable's Verlet reference positions, which an MPI one does not keep).
using Rows = std::map<std::int64_t, std::vector<double>>;
Rows by_id(const nrt::io::Snapshot& s, const std::string& skip = "") {
  std::vector<const nrt::io::Array*> fields;
  for (const auto& f : s.fields)
    if (f.name != skip) fields.push_back(&f);
  std::sort(fields.begin(), fields.end(), [](auto* a, auto* b) { return a->name < b->name; });
  Rows m;
  for (std::size_t i = 0; i < s.n; ++i) {
    std::vector<double>& row = m[s.id[i]];
    row.assign(s.r.begin() + static_cast<std::ptrdiff_t>(i * s.dim),
               s.r.begin() + static_cast<std::ptrdiff_t>((i + 1) * s.dim));
    row.push_back(s.gid[i]);
    for (const auto* f : fields)
      for (int q = 0; q < f->dim_components; ++q) row.push_back(f->data[i * f->dim_components + q]);
  }
  return m;
}

/// max over columns of max_id |a - b| / max_id max(|a|, |b|): the difference relative to the
/// column's scale (a velocity near zero is compared with the largest velocity). Infinity when the
/// particle sets differ.
double worst_difference(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b) {
  const Rows x = by_id(a, "nrt.list_r"), y = by_id(b, "nrt.list_r");
  if (x.size() != y.size() || x.empty()) return INFINITY;
  const std::size_t cols = x.begin()->second.size();
  std::vector<double> diff(cols, 0.0), scale(cols, 0.0);
  for (const auto& [id, row] : x) {
    auto it = y.find(id);
    if (it == y.end() || it->second.size() != cols) return INFINITY;
    for (std::size_t q = 0; q < cols; ++q) {
      diff[q] = std::max(diff[q], std::abs(row[q] - it->second[q]));
      scale[q] = std::max({scale[q], std::abs(row[q]), std::abs(it->second[q])});
    }
  }
  double worst = 0.0;
  for (std::size_t q = 0; q < cols; ++q)
    if (diff[q] > 0.0) worst = std::max(worst, diff[q] / scale[q]);
  for (std::size_t g = 0; g < a.globals.size() && g < b.globals.size(); ++g)
    for (int q = 0; q < a.globals[g].components; ++q) {
      const double x = a.globals[g].value[q], y = b.globals[g].value[q];
      if (x != y) worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), std::abs(y)));
    }
  return worst;
}

/// Bit equality, row order included.
void expect_identical(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b,
                      const std::string& what) {
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.id, b.id) << what;
  EXPECT_EQ(a.r, b.r) << what;
  ASSERT_EQ(a.fields.size(), b.fields.size()) << what;
  for (std::size_t f = 0; f < a.fields.size(); ++f)
    EXPECT_EQ(a.fields[f].data, b.fields[f].data) << what << ": field " << a.fields[f].name;
  ASSERT_EQ(a.globals.size(), b.globals.size()) << what;
  for (std::size_t g = 0; g < a.globals.size(); ++g)
    EXPECT_EQ(a.globals[g].value, b.globals[g].value) << what << ": " << a.globals[g].name;
}

/// Equal as particle sets (any row order), to the bit.
void expect_same_state(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b,
                       const std::string& what) {
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_TRUE(by_id(a) == by_id(b)) << what << ": particle values differ";
  ASSERT_EQ(a.globals.size(), b.globals.size()) << what;
  for (std::size_t g = 0; g < a.globals.size(); ++g)
    EXPECT_EQ(a.globals[g].value, b.globals[g].value) << what << ": " << a.globals[g].name;
}

void check_case(const CaseSpec& c) {
  fs::create_directories(work);
  for (const std::string dir : {"serial", "np1", "np2", "np2b", "np4"})
    fs::remove_all(work + "/out_" + c.name + "_" + dir);  // no earlier file passes for this run
  ASSERT_EQ(build(c, false), 0) << slurp(work + "/build_" + c.name + "_serial.stderr");
  ASSERT_EQ(build(c, true), 0) << slurp(work + "/build_" + c.name + "_mpi.stderr");
  const std::string flags = " --quiet --format hdf5 " + c.args + " --out out_" + c.name + "_";
  ASSERT_EQ(run("./" + c.name + "_serial" + flags + "serial", c.name + "_serial"), 0)
      << slurp(work + "/" + c.name + "_serial.stderr");
  for (const std::string np : {"1", "2", "2b", "4"}) {
    const std::string cmd = std::string(MPIEXEC) + " -n " + np.substr(0, 1) + " ./" + c.name +
                            "_mpi" + flags + "np" + np;
    const std::string log = c.name + "_np" + np;
    ASSERT_EQ(run(cmd, log), 0) << slurp(work + "/" + log + ".stderr");
    const std::string out = slurp(work + "/" + log + ".stdout");  // the summary, once (rank 0)
    EXPECT_EQ(out.find(" particles, "), out.rfind(" particles, ")) << out;
    EXPECT_NE(out.find(" s simulated in "), std::string::npos) << out;
  }
  const auto serial = outputs("out_" + c.name + "_serial", c.name);
  ASSERT_EQ(serial.size(), c.outputs);
  std::map<std::string, std::vector<nrt::io::Snapshot>> mpi;
  for (const std::string np : {"1", "2", "2b", "4"}) {
    mpi[np] = outputs("out_" + c.name + "_np" + np, c.name);
    ASSERT_EQ(mpi[np].size(), c.outputs) << np << " ranks";
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < c.outputs; ++k) {
    const std::string at = c.name + " output " + std::to_string(k);
    expect_identical(mpi["2"][k], mpi["2b"][k], at + ": 2 ranks twice");
    expect_same_state(mpi["2"][k], mpi["1"][k], at + ": 2 vs 1 ranks");
    expect_same_state(mpi["4"][k], mpi["1"][k], at + ": 4 vs 1 ranks");
    EXPECT_EQ(serial[k].time, mpi["1"][k].time) << at;
    EXPECT_EQ(serial[k].step, mpi["1"][k].step) << at;
    EXPECT_EQ(serial[k].n, mpi["4"][k].n) << at;
    worst = std::max(worst, worst_difference(serial[k], mpi["4"][k]));
  }
  EXPECT_LE(worst, c.tolerance) << c.name << ": serial vs 4 ranks";
  std::printf(
      "%s: %zu outputs of %zu particles; max relative |serial - MPI| = %.3g (allowed %.0e)\n",
      c.name.c_str(), c.outputs, serial.back().n, worst, c.tolerance);
}

const std::string cases = CASES_DIR;

// Tolerances MPI vs serial: not zero, because a pair sum or a global sum may add its terms in
// another order (see the top); measured on these cases: 0 for SPH and social force (their
// sums happen to meet their terms in the same order here), 4.7e-16 for gravity, 2.3e-8 for DEM.

// DEM: 320 spheres settling in a box, contacts with up to ~6 neighbours: a contact force summed in
// another order differs in the last bit, and the stiff Hertz contacts amplify that over 200 steps.
// The serial executable keeps a Verlet list (nrt/verlet.hpp), which visits neighbours in its
// reference cells' order, the MPI one scans the cells: measured 2.3e-8 relative after 200 steps.
TEST(NautcMpi, DemBed) {
  check_case({"dem", cases + "/dem.ntl", "", 1e-6, 5});
}

// SPH: ~290 particles, kernel sums over ~20 neighbours in another order, and an adaptive dt from a
// max() over particles (exact in both): the same schedule, values to rounding.
TEST(NautcMpi, SphDamBreak) {
  check_case({"sph", cases + "/sph.ntl", "", 1e-10, 6});
}

// Gravity (within all: the ring pass of r and m): 216 bodies, each force a sum of 215 terms, plain
// in the serial loop and compensated in the ring: differences of a few ulps of the force.
TEST(NautcMpi, GravityRingPass) {
  check_case({"gravity", cases + "/gravity.ntl", "", 1e-12, 4});
}

// Social force (examples/evacuation: 120 people, 1045 wall particles from point files, a global
// sum() each step), 40 steps.
TEST(NautcMpi, SocialForceEvacuation) {
  check_case({"evacuation", EXAMPLES_DIR "/evacuation/evacuation.ntl", "--max-steps 40", 1e-10, 5});
}

// Run-time checks stop every rank alike: a pair radius that the step makes grow past the cell
// (tests/e2e/cases/growing_radius.ntl: exit 2 at the fourth step, naming the pair) and a domain
// param that inverts the box (exit 1, its own message rather than the grid cutter's).
TEST(NautcMpi, RunTimeChecksStopEveryRank) {
  fs::create_directories(work);
  const CaseSpec growing{"growing", cases + "/../../e2e/cases/growing_radius.ntl", "", 0, 0};
  ASSERT_EQ(build(growing, true), 0) << slurp(work + "/build_growing_mpi.stderr");
  EXPECT_EQ(run(std::string(MPIEXEC) + " -n 2 ./growing_mpi --quiet --set grow_R=1 --out out_grow",
                "growing_np2"),
            2);
  EXPECT_NE(slurp(work + "/growing_np2.stderr")
                .find("touching: the interaction radius has grown to 2 at t = 3 (step 4)"),
            std::string::npos)
      << slurp(work + "/growing_np2.stderr");
  const CaseSpec domain{"param_domain", cases + "/param_domain.ntl", "", 0, 0};
  ASSERT_EQ(build(domain, true), 0) << slurp(work + "/build_param_domain_mpi.stderr");
  EXPECT_EQ(run(std::string(MPIEXEC) + " -n 2 ./param_domain_mpi --quiet --set L=-1 --out out_pd",
                "param_domain_np2"),
            1);
  const std::string err = slurp(work + "/param_domain_np2.stderr");
  EXPECT_NE(err.find("the domain's max must be above its min along x (-1 <= 0)"), std::string::npos)
      << err;
  EXPECT_EQ(err.find("too many for the cell grid"), std::string::npos) << err;
}

}  // namespace
