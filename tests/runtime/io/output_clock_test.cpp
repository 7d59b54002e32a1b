// The output schedule (runtime/src/output.hpp): output times without accumulated rounding.
#include <gtest/gtest.h>

#include "output.hpp"

namespace {

TEST(OutputClock, MultiplesOfAShortDecimalAreTheDecimalValues) {
  EXPECT_EQ(nrt::multiple(3, 0.1), 0.3);  // 3 * 0.1 is 0.30000000000000004
  EXPECT_NE(3 * 0.1, 0.3);
  EXPECT_EQ(nrt::multiple(7, 0.1), 0.7);
  EXPECT_EQ(nrt::multiple(10, 0.1), 1.0);
  EXPECT_EQ(nrt::multiple(3, 0.025), 0.075);
  EXPECT_EQ(nrt::multiple(123456, 1e-3), 123.456);
  EXPECT_EQ(nrt::multiple(5, 2.0), 10.0);
  EXPECT_EQ(nrt::multiple(0, 0.1), 0.0);
  // No short decimal form: the plain product.
  const double third = 1.0 / 3.0;
  EXPECT_EQ(nrt::multiple(3, third), 3 * third);
}

TEST(OutputClock, TimesDoNotAccumulateRounding) {
  nrt::OutputClock clock;
  double t = 0.0, sum = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    t = clock.next(t, 0.1);
    sum += 0.1;
    char want[32];
    std::snprintf(want, sizeof want, "%.1f", k / 10.0);
    EXPECT_EQ(t, std::strtod(want, nullptr)) << "output " << k;
  }
  EXPECT_EQ(t, 100.0);
  EXPECT_NE(sum, 100.0);  // what adding the interval each time gives
}

TEST(OutputClock, AChangedIntervalReanchorsAtTheCurrentOutput) {
  nrt::OutputClock clock;
  double t = clock.next(0.0, 0.1);  // 0.1
  t = clock.next(t, 0.1);           // 0.2
  EXPECT_EQ(t, 0.2);
  t = clock.next(t, 0.25);  // re-anchored at 0.2
  EXPECT_EQ(t, 0.2 + 0.25);
  EXPECT_EQ(clock.state().anchor, 0.2);
  EXPECT_EQ(clock.state().count, 1);
  t = clock.next(t, 0.25);
  EXPECT_EQ(t, 0.2 + 0.5);
  EXPECT_EQ(clock.state().count, 2);
}

TEST(OutputClock, ARestoredClockContinuesTheSameSchedule) {
  nrt::OutputClock a;
  double t = 0.0;
  for (int k = 0; k < 5; ++k) t = a.next(t, 0.3);
  nrt::OutputClock b;
  b.restore(a.state());
  double ta = t, tb = t;
  for (int k = 0; k < 20; ++k) {
    ta = a.next(ta, 0.3);
    tb = b.next(tb, 0.3);
    EXPECT_EQ(ta, tb);
  }
  EXPECT_EQ(ta, 7.5);
}

}  // namespace
