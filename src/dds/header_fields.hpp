#pragma once
// The standard fields of every message (std_msgs/Header, builtin_interfaces/Time) between the
// local time of a StampClock and the wire.
#include "builtin_interfaces/msg/Time.h"
#include "dds/stamp_clock.hpp"
#include "std_msgs/msg/Header.h"

namespace codrive::dds {

inline void setTime(builtin_interfaces_msg_dds__Time_& out, const StampClock& clock, double t_s) {
  const Stamp stamp = clock.stampOf(t_s);
  out.sec = stamp.sec;
  out.nanosec = stamp.nanosec;
}

/// frame_id is pointed at, not copied: a string that outlives the sample's write.
inline void setHeader(std_msgs_msg_dds__Header_& out, const StampClock& clock, double t_s, const char* frame_id) {
  setTime(out.stamp, clock, t_s);
  out.frame_id = const_cast<char*>(frame_id);  // dds_write only reads it
}

/// A ROS time's nanoseconds are below a second.
inline bool validTime(const builtin_interfaces_msg_dds__Time_& time) { return time.nanosec < 1000000000u; }

inline double localTimeOf(const builtin_interfaces_msg_dds__Time_& time, const StampClock& clock) {
  return clock.localOf(time.sec, time.nanosec);
}

}  // namespace codrive::dds
