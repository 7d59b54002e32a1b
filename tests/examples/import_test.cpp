// The paper's XML forms under examples/ import (`nautc import X.xml -o imported.ntl`) to cases
// that behave like the hand-written ones: both are built and run for 20 steps, and every output
// the two write agrees particle by particle (positions and every field they share) and in the
// globals they share, at every time both write an output. (tests/import covers what the importer
// writes; this checks the physics.)
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "example_util.hpp"

namespace {

using namespace naut::examples;

const std::string fast = "--no-native --opt 1";

/// Row k of a per-particle array of `w` values, keyed by particle id.
std::map<std::int64_t, std::vector<double>> by_id(const nrt::io::Snapshot& s,
                                                  const std::vector<double>& data, std::size_t w) {
  std::map<std::int64_t, std::vector<double>> m;
  for (std::size_t k = 0; k < s.n && (k + 1) * w <= data.size(); ++k)
    m[s.id[k]] = std::vector<double>(data.begin() + static_cast<long>(k * w),
                                     data.begin() + static_cast<long>((k + 1) * w));
  return m;
}

/// |a - b| <= tol · max(1, |a|, |b|) for every value of every particle.
void expect_same(const std::map<std::int64_t, std::vector<double>>& a,
                 const std::map<std::int64_t, std::vector<double>>& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  int reported = 0;
  for (const auto& [id, va] : a) {
    auto it = b.find(id);
    ASSERT_NE(it, b.end()) << what << ": particle " << id << " missing";
    ASSERT_EQ(va.size(), it->second.size()) << what;
    for (std::size_t c = 0; c < va.size(); ++c) {
      const double x = va[c], y = it->second[c];
      const double scale = std::max({1.0, std::abs(x), std::abs(y)});
      if (!(std::abs(x - y) <= tol * scale) && reported++ < 5)
        ADD_FAILURE() << what << ": particle " << id << " component " << c << ": " << x
                      << " (hand-written) vs " << y << " (imported)";
    }
  }
}

void compare(const nrt::io::Snapshot& hand, const nrt::io::Snapshot& imp, double tol,
             const std::string& file) {
  ASSERT_EQ(hand.n, imp.n) << file;
  ASSERT_EQ(hand.dim, imp.dim) << file;
  EXPECT_DOUBLE_EQ(hand.time, imp.time) << file;
  EXPECT_EQ(hand.step, imp.step) << file;
  const auto w = static_cast<std::size_t>(hand.dim);
  expect_same(by_id(hand, hand.r, w), by_id(imp, imp.r, w), tol, file + " r");
  int shared = 0;
  for (const auto& f : hand.fields) {
    const nrt::io::Array* g = imp.find_field(f.name);
    if (g == nullptr) continue;
    ++shared;
    const auto fw = static_cast<std::size_t>(f.dim_components);
    expect_same(by_id(hand, f.data, fw), by_id(imp, g->data, fw), tol, file + " " + f.name);
  }
  EXPECT_GT(shared, 0) << file << ": no field in common";
  for (const auto& g : hand.globals) {
    const nrt::io::Global* h = imp.find_global(g.name);
    if (h == nullptr) continue;
    for (int c = 0; c < g.components; ++c) {
      EXPECT_NEAR(g.value[c], h->value[c], tol * std::max(1.0, std::abs(g.value[c])))
          << file << " global " << g.name;
    }
  }
}

/// Imports examples/NAME/NAME.xml, builds it and the hand-written NAME.ntl, runs both for
/// `steps` steps and compares every output file.
void imported_matches_hand_written(const std::string& name, int steps, double tol) {
  const fs::path dir = fresh_copy(name, "import_" + name);
  const Result imp = nautc(dir, "import " + quote(name + ".xml") + " -o imported.ntl");
  ASSERT_EQ(imp.code, 0) << imp.out;
  ASSERT_TRUE(compile(dir, name + ".ntl", "hand", fast));
  ASSERT_TRUE(compile(dir, "imported.ntl", "imported", fast));
  const std::string args = " --quiet --threads 1 --format vtk --max-steps " + std::to_string(steps);
  const Result a = shell(dir, "./hand --out hand_out" + args);
  ASSERT_EQ(a.code, 0) << a.out;
  const Result b = shell(dir, "./imported --out imported_out" + args);
  ASSERT_EQ(b.code, 0) << b.out;
  // Outputs are compared where both write one at the same time. (The imported Cahn–Hilliard
  // case also writes one after its first step: its `print_interval` starts at dt, as in the
  // paper, before its first equation sets it to exp(t/45).)
  const auto hand = outputs(dir / "hand_out"), other = outputs(dir / "imported_out");
  std::map<double, fs::path> by_time;
  for (const auto& f : other) by_time[read(f).time] = f;
  int matched = 0;
  for (const auto& f : hand) {
    const auto h = read(f);
    auto it = by_time.find(h.time);
    if (it == by_time.end()) continue;
    ++matched;
    compare(h, read(it->second), tol, f.filename().string());
  }
  EXPECT_GE(matched, 2) << "at least the start and the end";
  ASSERT_FALSE(hand.empty());
  EXPECT_EQ(read(hand.back()).step, steps) << "the last output is the end of the run";
  EXPECT_TRUE(by_time.count(read(hand.back()).time)) << "both end at the same time";
}

// The damper's imported form groups the same arithmetic differently (the paper writes the walls'
// reaction as sum(a)*mass, the hand-written case sum(a*mass), and the angular frequency as
// 10*2*pi), so its numbers agree to rounding, not to the bit.
TEST(ImportedPaperCases, ParticleDamperMatchesTheHandWrittenCase) {
  imported_matches_hand_written("particle_damper", 20, 1e-9);
}
TEST(ImportedPaperCases, CahnHilliardSphereMatchesTheHandWrittenCase) {
  imported_matches_hand_written("cahn_hilliard_sphere", 20, 0);
}
TEST(ImportedPaperCases, EvacuationMatchesTheHandWrittenCase) {
  imported_matches_hand_written("evacuation", 20, 0);
}

}  // namespace
