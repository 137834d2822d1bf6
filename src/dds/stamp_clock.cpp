#include "dds/stamp_clock.hpp"

#include <chrono>
#include <cmath>

namespace codrive::dds {

namespace {
constexpr std::int64_t kNsPerS = 1000000000;
constexpr double kMaxOffset_s = 4e9;  // beyond a stamp's int32 seconds either way; its ns fit int64
}  // namespace

StampClock::StampClock() : epoch_ns_(systemNow_ns()) {}

std::int64_t StampClock::systemNow_ns() {
  // system_clock is CLOCK_REALTIME: the clock of ROS time and of DDS source timestamps.
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t StampClock::absolute_ns(double t_s) const {
  if (!(std::abs(t_s) < kMaxOffset_s)) return epoch_ns_;
  return epoch_ns_ + std::llround(t_s * 1e9);
}

Stamp StampClock::stampOf(double t_s) const {
  const std::int64_t ns = absolute_ns(t_s);
  std::int64_t sec = ns / kNsPerS;
  std::int64_t nanosec = ns % kNsPerS;
  if (nanosec < 0) {  // floor, so that nanosec is in [0, 1e9) before the Unix epoch too
    nanosec += kNsPerS;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(nanosec)};
}

double StampClock::localOf(std::int32_t sec, std::uint32_t nanosec) const {
  return localOf_s(static_cast<std::int64_t>(sec) * kNsPerS + static_cast<std::int64_t>(nanosec));
}

}  // namespace codrive::dds
