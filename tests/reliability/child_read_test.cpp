// The forked child that checks an .h5 restart file before the real read (runtime/src/io_read.cpp):
// a hang is bounded and becomes a clean "not a readable restart file (... timed out ...)" Error,
// a crash a clean Error naming the signal, a finished read (or clean failure) no Error.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "io_detail.hpp"
#include "nrt/io.hpp"

namespace {

using nrt::io::detail::child_read_bound_ms;
using nrt::io::detail::run_read_in_child;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(ReliabChildRead, HangingReadTimesOutWithACleanError) {
  // SIGALRM blocked in the caller (as a runtime thread may have it): the child unblocks it.
  sigset_t alarm_only, old;
  sigemptyset(&alarm_only);
  sigaddset(&alarm_only, SIGALRM);
  ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &alarm_only, &old), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const auto e = run_read_in_child(
      "restart.h5",
      [] {
        for (;;) pause();  // a library that never returns
        return true;
      },
      300);
  const double took = seconds_since(t0);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message,
            "restart.h5 is not a readable restart file (reading it timed out: the HDF5 library had "
            "not finished after 1 s)");
  EXPECT_GE(took, 0.25);
  EXPECT_LT(took, 5.0);
}

TEST(ReliabChildRead, BusyLoopIsBoundedToo) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto e = run_read_in_child(
      "busy.h5",
      [] {
        volatile std::uint64_t k = 0;
        for (;;) k = k + 1;  // CPU-bound, no system call to interrupt
        return true;
      },
      200);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->message.find("busy.h5 is not a readable restart file (reading it timed out"),
            std::string::npos)
      << e->message;
  EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(ReliabChildRead, CrashIsACleanErrorNamingTheSignal) {
  const auto e = run_read_in_child(
      "bad.h5",
      [] {
        std::raise(SIGSEGV);
        return true;
      },
      60'000);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message,
            "bad.h5 is not a readable restart file (the HDF5 library crashed reading it: "
            "segmentation fault)");
}

TEST(ReliabChildRead, FinishedChildIsNoErrorEitherWay) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(run_read_in_child(
                   "ok.h5", [] { return true; }, 60'000)
                   .has_value());
  // A clean failure: the real read in the process gives the located Error.
  EXPECT_FALSE(run_read_in_child(
                   "clean.h5", [] { return false; }, 60'000)
                   .has_value());
  EXPECT_LT(seconds_since(t0), 5.0);  // no wait for the bound
}

TEST(ReliabChildRead, BoundIsGenerousAndGrowsWithTheFileSize) {
  EXPECT_EQ(child_read_bound_ms(0), 60'000);
  EXPECT_EQ(child_read_bound_ms(100u << 20), 60'000 + 25'000);  // 100 MiB: 25 s more
  EXPECT_EQ(child_read_bound_ms(std::uintmax_t{1} << 30), 60'000 + 256'000);
}

}  // namespace
