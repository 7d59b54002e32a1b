// The progress line and the summary line (runtime/src/progress.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "progress.hpp"

namespace {

using nrt::progress::Span;
constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Progress, EtaByTime) {
  const Span run{0.0, 2.0, 0, -1};
  EXPECT_EQ(nrt::progress::progress_line(run, 0.5, 100, 4e6, 2.0),
            "t = 0.5 / 2, step 100, 2.00e6 particle-steps/s, ETA 6.0 s");
}

TEST(Progress, EtaByMaxStepsWhenTheyEndTheRunFirst) {
  // `run until t >= 100`, --max-steps 1000 from step 200: 250 of 1000 steps done, t far from 100.
  const Span run{1.0, 100.0, 200, 1200};
  EXPECT_DOUBLE_EQ(nrt::progress::fraction_done(run, 1.5, 450), 0.25);
  EXPECT_EQ(nrt::progress::progress_line(run, 1.5, 450, 1e3, 10.0),
            "t = 1.5 / 100, step 450 / 1200, 1.00e2 particle-steps/s, ETA 30.0 s");
}

TEST(Progress, EtaByStepsWithoutAnEndTime) {
  const Span run{0.0, inf, 0, 400};
  EXPECT_DOUBLE_EQ(nrt::progress::fraction_done(run, 123.0, 100), 0.25);
  EXPECT_EQ(nrt::progress::progress_line(run, 123.0, 100, 0.0, 1.0),
            "t = 123, step 100 / 400, 0 particle-steps/s, ETA 3.0 s");
}

TEST(Progress, NoEtaBeforeTheFirstStepOrWithoutAnEnd) {
  EXPECT_EQ(nrt::progress::progress_line({0.0, 1.0, 0, -1}, 0.0, 0, 0.0, 0.0),
            "t = 0 / 1, step 0, 0 particle-steps/s");
  EXPECT_EQ(nrt::progress::fraction_done({0.0, inf, 0, -1}, 5.0, 10), -1.0);
  EXPECT_EQ(nrt::progress::progress_line({0.0, inf, 0, -1}, 5.0, 10, 0.0, 1.0),
            "t = 5, step 10, 0 particle-steps/s");
}

TEST(Progress, FractionIsClampedToOne) {
  EXPECT_EQ(nrt::progress::fraction_done({0.0, 1.0, 0, -1}, 1.0 + 1e-12, 7), 1.0);
  EXPECT_EQ(nrt::progress::progress_line({0.0, 1.0, 0, 10}, 0.5, 10, 0.0, 4.0),
            "t = 0.5 / 1, step 10 / 10, 0 particle-steps/s, ETA 0.0 s");
}

TEST(Progress, SummaryLine) {
  EXPECT_EQ(nrt::progress::summary_line(567, 2000, 1.0, 0.81, 567.0 * 2000),
            "567 particles, 2000 steps, 1 s simulated in 0.81 s wall: 1.40e6 particle-steps/s");
  EXPECT_EQ(nrt::progress::summary_line(1, 0, 0.0, 0.0, 0.0),
            "1 particles, 0 steps, 0 s simulated in 0 s wall: 0 particle-steps/s");
}

TEST(Progress, RateFormat) {
  EXPECT_EQ(nrt::progress::rate(1.4e6), "1.40e6");
  EXPECT_EQ(nrt::progress::rate(9.996e6), "1.00e7");
  EXPECT_EQ(nrt::progress::rate(123.0), "1.23e2");
  EXPECT_EQ(nrt::progress::rate(0.0), "0");
}

}  // namespace
