#include "replan/delay_check_duration.hpp"

#include <gtest/gtest.h>

namespace foresight::mader {
namespace {

TEST(DelayCheckDuration, AFixedDurationIgnoresTheDelays) {
  DelayCheckDuration duration(0.125, AdaptiveDelayCheckOptions{});
  for (int k = 0; k < 50; ++k) duration.observe(1.0);
  EXPECT_EQ(duration.seconds(), 0.125);
}

TEST(DelayCheckDuration, AdaptiveBlendsTheLargestDelayOfEachWindowPlusTheMargin) {
  AdaptiveDelayCheckOptions adaptive;
  adaptive.enabled = true;
  adaptive.window = 3;
  adaptive.weight = 0.5;
  adaptive.margin = 0.075;
  DelayCheckDuration duration(0.075, adaptive);
  duration.observe(0.1);
  duration.observe(0.2);
  EXPECT_EQ(duration.seconds(), 0.075) << "no update before the window is full";
  duration.observe(0.05);
  // 0.5 * 0.075 + 0.5 * (0.2 + 0.075)
  EXPECT_NEAR(duration.seconds(), 0.175, 1e-15);
  // A clock offset can make a measured delay negative: it counts as 0.
  duration.observe(-0.3);
  duration.observe(-0.1);
  duration.observe(-0.2);
  // 0.5 * 0.175 + 0.5 * (0 + 0.075)
  EXPECT_NEAR(duration.seconds(), 0.125, 1e-15);
}

}  // namespace
}  // namespace foresight::mader
