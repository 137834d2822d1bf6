#pragma once
// TargetsMessage <-> codrive_msgs/msg/Targets on rt/codrive/targets (commands): the LLC's targets,
// stamped with the MPC tick; the trajectory's sample times relative to that stamp.
#include <vector>

#include "codrive_msgs/msg/Targets.h"
#include "dds/dds_type.hpp"
#include "loop/messages.hpp"

namespace codrive::dds {

template <>
struct DdsType<sim::TargetsMessage> {
  using type = codrive_msgs_msg_dds__Targets_;
  struct Scratch {
    std::vector<double> t_rel_s;  ///< the sample times relative to the tick, as sent
  };
  static constexpr const char* kTopic = "targets";
  static constexpr Qos kQos = Qos::kCommands;
  static const dds_topic_descriptor_t* descriptor() { return &codrive_msgs_msg_dds__Targets__desc; }
  static void toDds(const sim::TargetsMessage& value, const StampClock& clock, Scratch& scratch, type& out);
  static bool fromDds(const type& in, const StampClock& clock, sim::TargetsMessage& out);
};

}  // namespace codrive::dds
