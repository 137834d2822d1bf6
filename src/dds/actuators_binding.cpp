#include "dds/actuators_binding.hpp"

#include <algorithm>
#include <cstdint>

#include "dds/header_fields.hpp"

namespace codrive::dds {

namespace {
using sim::ActuatorProfile;
static_assert(codrive_msgs_msg_dds__Actuators_Constants_WHEEL_TORQUES ==
              static_cast<int>(ActuatorProfile::kWheelTorques));
static_assert(codrive_msgs_msg_dds__Actuators_Constants_AXLE_TORQUES ==
              static_cast<int>(ActuatorProfile::kAxleTorques));
static_assert(codrive_msgs_msg_dds__Actuators_Constants_ACKERMANN == static_cast<int>(ActuatorProfile::kAckermann));
}  // namespace

void DdsType<sim::ActuatorsMessage>::toDds(const sim::ActuatorsMessage& value, const StampClock& clock, Scratch&,
                                           type& out) {
  setHeader(out.header, clock, value.t_s, "");
  out.profile = static_cast<std::uint8_t>(value.profile);
  setTime(out.steering_stamp, clock, value.steering_t_s);
  out.steering_rad = value.steering_rad;
  std::copy(value.wheel_torque_nm.begin(), value.wheel_torque_nm.end(), out.wheel_torque_nm);
  std::copy(value.axle_torque_nm.begin(), value.axle_torque_nm.end(), out.axle_torque_nm);
  out.speed_mps = value.speed_mps;
  out.acceleration_mps2 = value.acceleration_mps2;
}

bool DdsType<sim::ActuatorsMessage>::fromDds(const type& in, const StampClock& clock, sim::ActuatorsMessage& out) {
  if (!validTime(in.header.stamp) || !validTime(in.steering_stamp) ||
      in.profile > codrive_msgs_msg_dds__Actuators_Constants_ACKERMANN)
    return false;
  out.t_s = localTimeOf(in.header.stamp, clock);
  out.profile = static_cast<ActuatorProfile>(in.profile);
  out.steering_t_s = localTimeOf(in.steering_stamp, clock);
  out.steering_rad = in.steering_rad;
  std::copy(in.wheel_torque_nm, in.wheel_torque_nm + 4, out.wheel_torque_nm.begin());
  std::copy(in.axle_torque_nm, in.axle_torque_nm + 2, out.axle_torque_nm.begin());
  out.speed_mps = in.speed_mps;
  out.acceleration_mps2 = in.acceleration_mps2;
  return true;
}

}  // namespace codrive::dds
