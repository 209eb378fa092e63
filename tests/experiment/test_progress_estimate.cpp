// The progress display's arithmetic against answers worked by hand: a run
// that ends on its distance before its duration, the ETA of a steady batch,
// and the clock text.
#include <gtest/gtest.h>

#include <cmath>

#include "leggo/experiment/progress_estimate.hpp"

namespace leggo::experiment {
namespace {

TEST(ProgressEstimate, ARunEndingOnItsDistanceCountsTheDistance) {
  // 20 m at 0.5 m/s ends at 40 s of a 60 s duration: at t = 20 s, 10 m
  // along, it is half way, not a third.
  EXPECT_DOUBLE_EQ(runFraction(20.0, 60.0, 10.0, 20.0), 0.5);
  // A stall leaves progress behind: the duration then says how far it is.
  EXPECT_DOUBLE_EQ(runFraction(45.0, 60.0, 2.0, 20.0), 0.75);
  EXPECT_DOUBLE_EQ(runFraction(30.0, 60.0, 0.0, 0.0), 0.5);  // no distance: the duration alone
  EXPECT_DOUBLE_EQ(runFraction(90.0, 60.0, 0.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(runFraction(1.0, 0.0, NAN, 0.0), 0.0);
}

TEST(ProgressEstimate, ASteadyBatchEndsWhenItsPaceSays) {
  // 30 of 60 runs in 90 s: 90 s more.
  EXPECT_DOUBLE_EQ(etaSeconds(30.0 / 60.0, 90.0), 90.0);
  // A quarter in 10 s: three quarters take 30 s.
  EXPECT_DOUBLE_EQ(etaSeconds(0.25, 10.0), 30.0);
  EXPECT_DOUBLE_EQ(etaSeconds(1.0, 10.0), 0.0);
  EXPECT_TRUE(std::isnan(etaSeconds(0.0, 10.0)));  // nothing done: no pace yet
  EXPECT_DOUBLE_EQ(perMinute(30.0, 90.0), 20.0);
  EXPECT_DOUBLE_EQ(perMinute(3.0, 0.5), 0.0);
}

TEST(ProgressEstimate, DurationsReadAsAClock) {
  EXPECT_EQ(clockText(7.4), "0:07");
  EXPECT_EQ(clockText(725.0), "12:05");
  EXPECT_EQ(clockText(3723.0), "1:02:03");
  EXPECT_EQ(clockText(NAN), "--:--");
  EXPECT_EQ(clockText(-1.0), "--:--");
}

}  // namespace
}  // namespace leggo::experiment
