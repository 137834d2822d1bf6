#pragma once
// VehicleState <-> codrive_msgs/msg/VehicleState on rt/codrive/state (sensor data): the estimate,
// stamped with the time it holds, its pose in the "map" frame.
#include "codrive_msgs/msg/VehicleState.h"
#include "core/signals.hpp"
#include "dds/dds_type.hpp"

namespace codrive::dds {

template <>
struct DdsType<VehicleState> {
  using type = codrive_msgs_msg_dds__VehicleState_;
  struct Scratch {};
  static constexpr const char* kTopic = "state";
  static constexpr Qos kQos = Qos::kSensorData;
  static constexpr const char* kFrameId = "map";  ///< the inertial frame of x_m, y_m, psi_rad
  static const dds_topic_descriptor_t* descriptor() { return &codrive_msgs_msg_dds__VehicleState__desc; }
  static void toDds(const VehicleState& value, const StampClock& clock, Scratch& scratch, type& out);
  static bool fromDds(const type& in, const StampClock& clock, VehicleState& out);
};

}  // namespace codrive::dds
