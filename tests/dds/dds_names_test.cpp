// The generated types and the topics carry the names ROS 2's Cyclone middleware gives them, so a
// ROS 2 node sees rt/codrive/state as /codrive/state of type codrive_msgs/msg/VehicleState.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "dds/bindings.hpp"
#include "dds/dds_sender.hpp"
#include "dds/participant.hpp"
#include "loopback_domain.hpp"

namespace codrive::dds {
namespace {

template <class T>
std::string typeNameOf() {
  return DdsType<T>::descriptor()->m_typename;
}

TEST(DdsNames, TypesAreNamedAsRos2NamesThemOnTheWire) {
  EXPECT_EQ(typeNameOf<VehicleState>(), "codrive_msgs::msg::dds_::VehicleState_");
  EXPECT_EQ(typeNameOf<sim::TargetsMessage>(), "codrive_msgs::msg::dds_::Targets_");
  EXPECT_EQ(typeNameOf<sim::ActuatorsMessage>(), "codrive_msgs::msg::dds_::Actuators_");
  EXPECT_EQ(typeNameOf<sim::MissionCommandMessage>(), "codrive_msgs::msg::dds_::MissionCommand_");
  EXPECT_EQ(typeNameOf<sim::MissionStateMessage>(), "codrive_msgs::msg::dds_::MissionState_");
  EXPECT_EQ(std::string(std_msgs_msg_dds__Header__desc.m_typename), "std_msgs::msg::dds_::Header_");
  EXPECT_EQ(std::string(builtin_interfaces_msg_dds__Time__desc.m_typename), "builtin_interfaces::msg::dds_::Time_");
}

TEST(DdsNames, TheHeaderIsTheFirstFieldAsInRos2) {
  // ROS 2's std_msgs/Header: stamp {int32 sec, uint32 nanosec}, then frame_id
  static_assert(sizeof(builtin_interfaces_msg_dds__Time_::sec) == 4);
  static_assert(sizeof(builtin_interfaces_msg_dds__Time_::nanosec) == 4);
  EXPECT_EQ(offsetof(codrive_msgs_msg_dds__VehicleState_, header), 0u);
  EXPECT_EQ(offsetof(codrive_msgs_msg_dds__Targets_, header), 0u);
  EXPECT_EQ(offsetof(codrive_msgs_msg_dds__Actuators_, header), 0u);
  EXPECT_EQ(offsetof(codrive_msgs_msg_dds__MissionCommand_, header), 0u);
  EXPECT_EQ(offsetof(codrive_msgs_msg_dds__MissionState_, header), 0u);
}

TEST(DdsNames, TheConstantsAreTheCodriveEnumerators) {
  EXPECT_EQ(codrive_msgs_msg_dds__Targets_Constants_CAUSE_NONE, static_cast<int>(sim::TakeOver::kNone));
  EXPECT_EQ(codrive_msgs_msg_dds__Targets_Constants_CAUSE_DEPARTS_FROM_PLAN,
            static_cast<int>(sim::TakeOver::kDepartsFromPlan));
  EXPECT_EQ(codrive_msgs_msg_dds__Actuators_Constants_WHEEL_TORQUES, 0);
  EXPECT_EQ(codrive_msgs_msg_dds__Actuators_Constants_AXLE_TORQUES, 1);
  EXPECT_EQ(codrive_msgs_msg_dds__Actuators_Constants_ACKERMANN, 2);
  EXPECT_EQ(codrive_msgs_msg_dds__MissionCommand_Constants_GO, 1);
  EXPECT_EQ(codrive_msgs_msg_dds__MissionCommand_Constants_STOP, 2);
  EXPECT_EQ(codrive_msgs_msg_dds__MissionState_Constants_READY, 1);
  EXPECT_EQ(codrive_msgs_msg_dds__MissionState_Constants_EMERGENCY, 4);
}

TEST(DdsNames, TopicsAreRtCodriveName) {
  DdsConfig config = test::loopbackDds();
  config.topic_prefix = DdsConfig{}.topic_prefix;
  const Participant participant(config);
  EXPECT_EQ(participant.topicName(DdsType<VehicleState>::kTopic), "rt/codrive/state");
  EXPECT_EQ(participant.topicName(DdsType<sim::TargetsMessage>::kTopic), "rt/codrive/targets");
  EXPECT_EQ(participant.topicName(DdsType<sim::ActuatorsMessage>::kTopic), "rt/codrive/actuators");
  EXPECT_EQ(participant.topicName(DdsType<sim::MissionCommandMessage>::kTopic), "rt/codrive/mission");
  EXPECT_EQ(participant.topicName(DdsType<sim::MissionStateMessage>::kTopic), "rt/codrive/mission_state");

  // the topic Cyclone made has that name and type
  const StampClock clock;
  const DdsSender<VehicleState> sender(participant, clock);
  EXPECT_EQ(sender.topicName(), "rt/codrive/state");
}

TEST(DdsNames, EachMessageHasItsQosProfile) {
  EXPECT_EQ(DdsType<VehicleState>::kQos, Qos::kSensorData);
  EXPECT_EQ(DdsType<sim::TargetsMessage>::kQos, Qos::kCommands);
  EXPECT_EQ(DdsType<sim::ActuatorsMessage>::kQos, Qos::kCommands);
  EXPECT_EQ(DdsType<sim::MissionCommandMessage>::kQos, Qos::kCommands);
  EXPECT_EQ(DdsType<sim::MissionStateMessage>::kQos, Qos::kLatched);
}

TEST(DdsNames, QosProfilesAreRos2s) {
  struct Expected {
    Qos qos;
    dds_reliability_kind_t reliability;
    dds_durability_kind_t durability;
    int32_t depth;
  };
  for (const Expected& e : {Expected{Qos::kSensorData, DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1},
                            Expected{Qos::kCommands, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10},
                            Expected{Qos::kLatched, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1}}) {
    const QosPtr qos = makeQos(e.qos);
    dds_reliability_kind_t reliability;
    dds_duration_t blocking;
    dds_durability_kind_t durability;
    dds_history_kind_t history;
    int32_t depth = 0;
    ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &blocking));
    ASSERT_TRUE(dds_qget_durability(qos.get(), &durability));
    ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
    EXPECT_EQ(reliability, e.reliability) << toString(e.qos);
    EXPECT_EQ(durability, e.durability) << toString(e.qos);
    EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST) << toString(e.qos);
    EXPECT_EQ(depth, e.depth) << toString(e.qos);
  }
}

}  // namespace
}  // namespace codrive::dds
