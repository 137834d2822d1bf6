// Local time to ROS time and back: within a nanosecond, seconds floored so that nanoseconds are
// in [0, 1e9) also before the epoch; the default epoch is now.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "dds/stamp_clock.hpp"

namespace codrive::dds {
namespace {

TEST(StampClock, LocalTimeRoundTripWithinANanosecond) {
  const StampClock clock(1712345678LL * 1000000000LL + 987654321LL);
  for (double t_s : {0.0, 1e-9, 0.0005, 0.5, 12.345678901, 1234.567890123, 86400.000000001, -3.25}) {
    const Stamp stamp = clock.stampOf(t_s);
    EXPECT_LT(stamp.nanosec, 1000000000u) << t_s;
    EXPECT_NEAR(clock.localOf(stamp.sec, stamp.nanosec), t_s, 1e-9) << t_s;
    EXPECT_NEAR(clock.localOf_s(clock.absolute_ns(t_s)), t_s, 1e-9) << t_s;
  }
}

TEST(StampClock, StampsAreAbsolute) {
  const StampClock clock(5LL * 1000000000LL + 250000000LL);  // 5.25 s after the Unix epoch
  const Stamp s = clock.stampOf(1.0);
  EXPECT_EQ(s.sec, 6);
  EXPECT_EQ(s.nanosec, 250000000u);
  const Stamp before = clock.stampOf(-6.75);  // 1.5 s before the Unix epoch
  EXPECT_EQ(before.sec, -2);
  EXPECT_EQ(before.nanosec, 500000000u);
  // a clock with another epoch reads the same stamp as its own local time
  const StampClock other(3LL * 1000000000LL);
  EXPECT_NEAR(other.localOf(s.sec, s.nanosec), 3.25, 1e-9);
}

TEST(StampClock, TheDefaultEpochIsNow) {
  const std::int64_t before = StampClock::systemNow_ns();
  const StampClock clock;
  const std::int64_t after = StampClock::systemNow_ns();
  EXPECT_GE(clock.epoch_ns(), before);
  EXPECT_LE(clock.epoch_ns(), after);
  EXPECT_GE(clock.now_s(), 0.0);
  EXPECT_LT(clock.now_s(), 1.0);
}

TEST(StampClock, ATimeThatIsNotFiniteIsTheEpoch) {
  const StampClock clock(42);
  EXPECT_EQ(clock.absolute_ns(std::numeric_limits<double>::quiet_NaN()), 42);
  EXPECT_EQ(clock.absolute_ns(std::numeric_limits<double>::infinity()), 42);
}

}  // namespace
}  // namespace codrive::dds
