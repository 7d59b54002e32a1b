// Soak (label `slow`): 10^6 steps of a small case and 100 steps of a 10^6-particle case, the
// resident set size sampled from /proc while they run: it must stay flat (no growth from the
// second quarter of the run to its last beyond a small allowance for allocator noise).
#include <gmock/gmock.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "rely_util.hpp"

namespace naut::rely {
namespace {

/// VmRSS of `pid` in KiB, 0 once it is gone.
long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

struct Samples {
  Result result;
  std::vector<long> rss;  ///< KiB, every ~100 ms
  double seconds = 0;
};

Samples run_sampled(const fs::path& dir, const std::string& exe,
                    const std::vector<std::string>& args) {
  Samples s;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawn(dir, exe, args);
  for (;;) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 ||
        info.si_pid != 0)
      break;  // exited (reaped by finish below)
    if (const long kb = rss_kb(pid); kb > 0) s.rss.push_back(kb);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  s.result = finish(dir, pid);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

/// Steady state: the largest RSS in the last quarter of the run is at most the largest in its
/// second quarter (after set-up, with at least one output written) plus `allowance` KiB.
void expect_flat(const Samples& s, long allowance_kb) {
  ASSERT_GE(s.rss.size(), 8u) << "too few samples";
  const std::size_t q = s.rss.size() / 4;
  const long early = *std::max_element(s.rss.begin() + q, s.rss.begin() + 2 * q);
  const long late = *std::max_element(s.rss.end() - q, s.rss.end());
  ::testing::Test::RecordProperty("rss_early_kb", std::to_string(early));
  ::testing::Test::RecordProperty("rss_late_kb", std::to_string(late));
  ::testing::Test::RecordProperty("seconds", std::to_string(s.seconds));
  EXPECT_LE(late, early + allowance_kb) << "RSS grew from " << early << " KiB to " << late;
}

TEST(Soak, AMillionStepsOfASmallCaseKeepMemoryFlat) {
  const fs::path d = workdir("soak_small");
  const std::string exe = compile(d, "soak_small");
  ASSERT_FALSE(exe.empty());
  const Samples s = run_sampled(d, exe, {"--quiet", "--format", "none", "--threads", "1"});
  ASSERT_EQ(s.result.code, 0) << s.result.err;
  EXPECT_THAT(s.result.out, ::testing::HasSubstr("1000000 steps"));
  expect_flat(s, 1024);
}

TEST(Soak, AMillionParticlesKeepMemoryFlat) {
  const fs::path d = workdir("soak_big");
  const std::string exe = compile(d, "soak_big");
  ASSERT_FALSE(exe.empty());
  const Samples s = run_sampled(d, exe, {"--quiet", "--out", "o", "--threads", "2"});
  ASSERT_EQ(s.result.code, 0) << s.result.err;
  EXPECT_THAT(s.result.out, ::testing::HasSubstr("1000000 particles, 100 steps"));
  EXPECT_EQ(check_outputs(d / "o"), "");
  expect_flat(s, 16 * 1024);  // a 10^6-particle VTK is ~100 MB of text built in memory
}

}  // namespace
}  // namespace naut::rely
