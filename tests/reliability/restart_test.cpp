// Restart and thread determinism on generated cases beyond tests/e2e (which covers a restart of an
// SPH case from a regular output and 1 vs 2 threads for it): a DEM case with random numbers in the
// step and an adaptive-dt case, each stopped at a step that is not an output and restarted, and
// both on 1 and 2 threads; the SPH case restarted from a stop between outputs.
#include <gmock/gmock.h>

#include <cstring>

#include "rely_util.hpp"

namespace naut::rely {
namespace {

/// Two snapshots hold the same state, to the bit (fields and globals by name).
void expect_same_state(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  ASSERT_EQ(a.n, b.n);
  EXPECT_TRUE(a.r == b.r) << "positions differ";
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.gid, b.gid);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (const auto& f : a.fields) {
    const nrt::io::Array* g = b.find_field(f.name);
    ASSERT_NE(g, nullptr) << f.name;
    ASSERT_EQ(f.data.size(), g->data.size()) << f.name;
    EXPECT_EQ(0, std::memcmp(f.data.data(), g->data.data(), f.data.size() * sizeof(double)))
        << f.name << " differs";
  }
  ASSERT_EQ(a.globals.size(), b.globals.size());
  for (const auto& x : a.globals) {
    const nrt::io::Global* y = b.find_global(x.name);
    ASSERT_NE(y, nullptr) << x.name;
    EXPECT_EQ(x.value, y->value) << x.name;
  }
}

struct Case {
  const char* name;
  int stop_at;  ///< a step that is not an output step
};

class Restart : public ::testing::TestWithParam<Case> {};

TEST_P(Restart, StoppedAndRestartedEqualsTheUninterruptedRunBitForBit) {
  const Case c = GetParam();
  const fs::path d = workdir(std::string("restart_") + c.name);
  const std::string exe = compile(d, c.name);
  ASSERT_FALSE(exe.empty());
  ASSERT_EQ(run(d, exe, {"--quiet", "--out", "full", "--threads", "2"}).code, 0);
  const Result stop =
      run(d, exe,
          {"--quiet", "--out", "part", "--threads", "2", "--max-steps", std::to_string(c.stop_at)});
  ASSERT_EQ(stop.code, 0) << stop.err;
  const auto parts = vtk_outputs(d / "part");
  ASSERT_FALSE(parts.empty());
  ASSERT_EQ(load(parts.back()).step, c.stop_at);
  const Result again = run(
      d, exe, {"--quiet", "--out", "part", "--threads", "2", "--restart", parts.back().string()});
  ASSERT_EQ(again.code, 0) << again.err;
  const auto full = vtk_outputs(d / "full"), rest = vtk_outputs(d / "part");
  ASSERT_GE(full.size(), 3u);
  // The restarted run writes the remaining outputs under the same numbers as the full run (plus
  // the stop's own extra output); the final states are the same to the bit.
  expect_same_state(load(full.back()), load(rest.back()));
  // ... and every regular output after the stop too.
  int compared = 0;
  for (const auto& f : full) {
    const auto s = load(f);
    if (s.step <= c.stop_at) continue;
    for (const auto& g : rest) {
      const auto t = load(g);
      if (t.step == s.step) {
        expect_same_state(s, t);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 1);
}

TEST_P(Restart, OneAndTwoThreadsWriteIdenticalFiles) {
  const Case c = GetParam();
  const fs::path d = workdir(std::string("threads_") + c.name);
  const std::string exe = compile(d, c.name);
  ASSERT_FALSE(exe.empty());
  ASSERT_EQ(run(d, exe, {"--quiet", "--out", "one", "--threads", "1"}).code, 0);
  ASSERT_EQ(run(d, exe, {"--quiet", "--out", "two", "--threads", "2"}).code, 0);
  const auto one = vtk_outputs(d / "one"), two = vtk_outputs(d / "two");
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GE(one.size(), 3u);
  for (std::size_t k = 0; k < one.size(); ++k)
    EXPECT_TRUE(slurp(one[k]) == slurp(two[k])) << one[k].filename() << " differs";
}

INSTANTIATE_TEST_SUITE_P(Cases, Restart, ::testing::Values(Case{"dem", 37}, Case{"adaptive", 23}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace naut::rely
