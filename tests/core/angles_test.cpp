#include "core/angles.hpp"

#include <gtest/gtest.h>

namespace codrive::core {
namespace {

TEST(Angles, WrapAngleIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);     // +pi stays
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);    // -pi maps to +pi
  EXPECT_NEAR(wrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrapAngle(-7.0 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(100.0), 100.0 - 32.0 * kPi, 1e-12);
}

TEST(Angles, WrapPeriodicIntoPeriod) {
  EXPECT_DOUBLE_EQ(wrapPeriodic(5.0, 10.0), 5.0);
  EXPECT_DOUBLE_EQ(wrapPeriodic(-1.0, 10.0), 9.0);
  EXPECT_DOUBLE_EQ(wrapPeriodic(10.0, 10.0), 0.0);
  EXPECT_NEAR(wrapPeriodic(-30.5, 10.0), 9.5, 1e-12);
  const double tiny = wrapPeriodic(-1e-18, 10.0);  // rounds to the period itself in fmod
  EXPECT_GE(tiny, 0.0);
  EXPECT_LT(tiny, 10.0);
}

}  // namespace
}  // namespace codrive::core
