#pragma once
// Between a process's local time and the absolute stamps on the wire. Components run on the
// local executor's clock: t_s, seconds since the process's epoch. A message's stamp is absolute,
// as ROS time is: the system clock (CLOCK_REALTIME) in seconds and nanoseconds since the Unix
// epoch, so two processes with different epochs agree on when a stamp was.
#include <cstdint>

namespace codrive::dds {

/// A ROS time (builtin_interfaces/Time): 0 <= nanosec < 1e9, also before the Unix epoch.
struct Stamp {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};

class StampClock {
 public:
  /// Epoch: the system clock now.
  StampClock();
  /// Epoch: `epoch_ns` on the system clock (ns since the Unix epoch).
  explicit StampClock(std::int64_t epoch_ns) : epoch_ns_(epoch_ns) {}

  std::int64_t epoch_ns() const { return epoch_ns_; }

  /// Local time t_s as ns since the Unix epoch (rounded to the nearest ns; a t_s that is not
  /// finite counts as the epoch).
  std::int64_t absolute_ns(double t_s) const;
  /// And back.
  double localOf_s(std::int64_t absolute_ns) const { return static_cast<double>(absolute_ns - epoch_ns_) * 1e-9; }

  /// Local time t_s as a stamp.
  Stamp stampOf(double t_s) const;
  /// A stamp as local time (nanosec as given, also beyond a second).
  double localOf(std::int32_t sec, std::uint32_t nanosec) const;

  /// The local time now (the system clock's).
  double now_s() const { return localOf_s(systemNow_ns()); }
  /// The system clock now, ns since the Unix epoch.
  static std::int64_t systemNow_ns();

 private:
  std::int64_t epoch_ns_;
};

}  // namespace codrive::dds
