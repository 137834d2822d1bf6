// Each codrive message survives the trip to its DDS type and back: every value, the sequences,
// the stamps within a nanosecond; sequences are shown to dds_write, not copied; a sample that is
// no codrive message is refused.
#include <gtest/gtest.h>

#include <cstdint>

#include "dds/bindings.hpp"

namespace codrive::dds {
namespace {

// an epoch of 2023 on the system clock, not a whole second
const StampClock kConvertClock(1700000000LL * 1000000000LL + 123456789LL);
constexpr double kStamp_s = 1e-9;

template <class T>
T roundTrip(const T& value, typename DdsType<T>::Scratch& scratch) {
  typename DdsType<T>::type sample{};
  DdsType<T>::toDds(value, kConvertClock, scratch, sample);
  T back{};
  EXPECT_TRUE(DdsType<T>::fromDds(sample, kConvertClock, back));
  return back;
}

TEST(DdsConvert, VehicleStateRoundTrip) {
  VehicleState x;
  x.t_s = 12.345678901;
  x.x_m = 1.5, x.y_m = -2.25, x.psi_rad = 0.75, x.vx_mps = 17.5, x.vy_mps = -0.3, x.r_radps = 0.9;
  x.ax_mps2 = -8.1, x.ay_mps2 = 14.2, x.delta_rad = 0.12, x.ddelta_radps = -0.4;
  x.omega_radps = {80.1, 80.2, 81.3, 81.4};
  DdsType<VehicleState>::Scratch scratch;
  typename DdsType<VehicleState>::type sample{};
  DdsType<VehicleState>::toDds(x, kConvertClock, scratch, sample);
  EXPECT_STREQ(sample.header.frame_id, "map");
  const VehicleState y = roundTrip(x, scratch);
  EXPECT_NEAR(y.t_s, x.t_s, kStamp_s);
  EXPECT_EQ(y.x_m, x.x_m);
  EXPECT_EQ(y.y_m, x.y_m);
  EXPECT_EQ(y.psi_rad, x.psi_rad);
  EXPECT_EQ(y.vx_mps, x.vx_mps);
  EXPECT_EQ(y.vy_mps, x.vy_mps);
  EXPECT_EQ(y.r_radps, x.r_radps);
  EXPECT_EQ(y.ax_mps2, x.ax_mps2);
  EXPECT_EQ(y.ay_mps2, x.ay_mps2);
  EXPECT_EQ(y.delta_rad, x.delta_rad);
  EXPECT_EQ(y.ddelta_radps, x.ddelta_radps);
  EXPECT_EQ(y.omega_radps, x.omega_radps);
}

sim::TargetsMessage targetsExample(int samples) {
  sim::TargetsMessage m;
  m.t_s = 101.025;
  m.emergency = true;
  m.cause = sim::TakeOver::kStaleEstimate;
  m.computation_time_s = 0.0123;
  TargetTrajectory& tr = m.targets;
  for (int i = 0; i < samples; ++i) {
    tr.t_s.push_back(m.t_s + 0.0375 * i);
    tr.ax_mps2.push_back(-1.0 - i);
    tr.vx_mps.push_back(10.0 + 0.1 * i);
    tr.r_radps.push_back(0.01 * i);
    tr.delta_rad.push_back(-0.002 * i);
    tr.ddelta_radps.push_back(0.5 - 0.01 * i);
    tr.fm_n.push_back(100.0 * i);
    tr.mtv_nm.push_back(-3.0 * i);
  }
  return m;
}

TEST(DdsConvert, TargetsRoundTrip) {
  const sim::TargetsMessage m = targetsExample(41);
  DdsType<sim::TargetsMessage>::Scratch scratch;
  const sim::TargetsMessage back = roundTrip(m, scratch);
  EXPECT_NEAR(back.t_s, m.t_s, kStamp_s);
  EXPECT_EQ(back.emergency, m.emergency);
  EXPECT_EQ(back.cause, m.cause);
  EXPECT_EQ(back.computation_time_s, m.computation_time_s);
  ASSERT_EQ(back.targets.size(), m.targets.size());
  for (std::size_t i = 0; i < m.targets.size(); ++i) EXPECT_NEAR(back.targets.t_s[i], m.targets.t_s[i], kStamp_s) << i;
  EXPECT_EQ(back.targets.ax_mps2, m.targets.ax_mps2);
  EXPECT_EQ(back.targets.vx_mps, m.targets.vx_mps);
  EXPECT_EQ(back.targets.r_radps, m.targets.r_radps);
  EXPECT_EQ(back.targets.delta_rad, m.targets.delta_rad);
  EXPECT_EQ(back.targets.ddelta_radps, m.targets.ddelta_radps);
  EXPECT_EQ(back.targets.fm_n, m.targets.fm_n);
  EXPECT_EQ(back.targets.mtv_nm, m.targets.mtv_nm);
}

TEST(DdsConvert, TargetsSampleTimesAreRelativeToTheTick) {
  const sim::TargetsMessage m = targetsExample(3);
  DdsType<sim::TargetsMessage>::Scratch scratch;
  codrive_msgs_msg_dds__Targets_ sample{};
  DdsType<sim::TargetsMessage>::toDds(m, kConvertClock, scratch, sample);
  ASSERT_EQ(sample.t_rel_s._length, 3u);
  EXPECT_NEAR(sample.t_rel_s._buffer[0], 0.0, 1e-12);
  EXPECT_NEAR(sample.t_rel_s._buffer[2], 0.075, 1e-12);
  EXPECT_EQ(sample.cause, codrive_msgs_msg_dds__Targets_Constants_CAUSE_STALE_ESTIMATE);
}

TEST(DdsConvert, TargetsAreShownToTheWriterNotCopied) {
  const sim::TargetsMessage m = targetsExample(5);
  DdsType<sim::TargetsMessage>::Scratch scratch;
  codrive_msgs_msg_dds__Targets_ sample{};
  DdsType<sim::TargetsMessage>::toDds(m, kConvertClock, scratch, sample);
  EXPECT_EQ(sample.ax_mps2._buffer, m.targets.ax_mps2.data());
  EXPECT_EQ(sample.mtv_nm._buffer, m.targets.mtv_nm.data());
  EXPECT_FALSE(sample.ax_mps2._release);  // not Cyclone's to free
  EXPECT_EQ(sample.ax_mps2._length, 5u);
}

TEST(DdsConvert, AReusedTargetsMessageKeepsItsBuffers) {
  DdsType<sim::TargetsMessage>::Scratch scratch;
  codrive_msgs_msg_dds__Targets_ large{}, small{};
  const sim::TargetsMessage m40 = targetsExample(40), m30 = targetsExample(30);
  DdsType<sim::TargetsMessage>::toDds(m40, kConvertClock, scratch, large);
  sim::TargetsMessage out;
  ASSERT_TRUE(DdsType<sim::TargetsMessage>::fromDds(large, kConvertClock, out));
  const double* vx = out.targets.vx_mps.data();
  const double* t = out.targets.t_s.data();
  DdsType<sim::TargetsMessage>::Scratch scratch30;
  DdsType<sim::TargetsMessage>::toDds(m30, kConvertClock, scratch30, small);
  ASSERT_TRUE(DdsType<sim::TargetsMessage>::fromDds(small, kConvertClock, out));
  EXPECT_EQ(out.targets.vx_mps.data(), vx);
  EXPECT_EQ(out.targets.t_s.data(), t);
  EXPECT_EQ(out.targets.size(), 30u);
}

TEST(DdsConvert, TargetsOfUnequalLengthsOrAnUnknownCauseAreRefused) {
  const sim::TargetsMessage m = targetsExample(4);
  DdsType<sim::TargetsMessage>::Scratch scratch;
  codrive_msgs_msg_dds__Targets_ sample{};
  DdsType<sim::TargetsMessage>::toDds(m, kConvertClock, scratch, sample);
  sim::TargetsMessage out;
  sample.fm_n._length = 3;
  EXPECT_FALSE(DdsType<sim::TargetsMessage>::fromDds(sample, kConvertClock, out));
  sample.fm_n._length = 4;
  sample.cause = codrive_msgs_msg_dds__Targets_Constants_CAUSE_MISSION_FINISHED + 1;  // beyond the last
  EXPECT_FALSE(DdsType<sim::TargetsMessage>::fromDds(sample, kConvertClock, out));
  sample.cause = 0;
  sample.header.stamp.nanosec = 1000000000u;
  EXPECT_FALSE(DdsType<sim::TargetsMessage>::fromDds(sample, kConvertClock, out));
}

TEST(DdsConvert, ActuatorsRoundTrip) {
  sim::ActuatorsMessage a;
  a.t_s = 3.001;
  a.profile = sim::ActuatorProfile::kAxleTorques;
  a.steering_t_s = 2.9955;
  a.steering_rad = -0.21;
  a.wheel_torque_nm = {120.0, 121.5, -40.0, -41.25};
  a.axle_torque_nm = {241.5, -81.25};
  a.speed_mps = 12.5;
  a.acceleration_mps2 = -3.5;
  DdsType<sim::ActuatorsMessage>::Scratch scratch;
  const sim::ActuatorsMessage b = roundTrip(a, scratch);
  EXPECT_NEAR(b.t_s, a.t_s, kStamp_s);
  EXPECT_EQ(b.profile, a.profile);
  EXPECT_NEAR(b.steering_t_s, a.steering_t_s, kStamp_s);
  EXPECT_EQ(b.steering_rad, a.steering_rad);
  EXPECT_EQ(b.wheel_torque_nm, a.wheel_torque_nm);
  EXPECT_EQ(b.axle_torque_nm, a.axle_torque_nm);
  EXPECT_EQ(b.speed_mps, a.speed_mps);
  EXPECT_EQ(b.acceleration_mps2, a.acceleration_mps2);

  codrive_msgs_msg_dds__Actuators_ sample{};
  DdsType<sim::ActuatorsMessage>::toDds(a, kConvertClock, scratch, sample);
  EXPECT_EQ(sample.profile, codrive_msgs_msg_dds__Actuators_Constants_AXLE_TORQUES);
  sample.profile = 3;
  sim::ActuatorsMessage out;
  EXPECT_FALSE(DdsType<sim::ActuatorsMessage>::fromDds(sample, kConvertClock, out));
}

TEST(DdsConvert, MissionCommandRoundTrip) {
  for (sim::MissionCommand c : {sim::MissionCommand::kGo, sim::MissionCommand::kStop}) {
    sim::MissionCommandMessage m;
    m.t_s = 0.5;
    m.command = c;
    DdsType<sim::MissionCommandMessage>::Scratch scratch;
    const sim::MissionCommandMessage back = roundTrip(m, scratch);
    EXPECT_NEAR(back.t_s, m.t_s, kStamp_s);
    EXPECT_EQ(back.command, c) << toString(c);
  }
  codrive_msgs_msg_dds__MissionCommand_ sample{};  // command 0: none
  sim::MissionCommandMessage out;
  EXPECT_FALSE(DdsType<sim::MissionCommandMessage>::fromDds(sample, kConvertClock, out));
}

TEST(DdsConvert, MissionStateRoundTrip) {
  sim::MissionStateMessage m;
  m.t_s = 250.75;
  m.state = sim::MissionState::kEmergency;
  m.cause = "plan_leaves_track";
  m.laps = 7;
  DdsType<sim::MissionStateMessage>::Scratch scratch;
  const sim::MissionStateMessage back = roundTrip(m, scratch);
  EXPECT_NEAR(back.t_s, m.t_s, kStamp_s);
  EXPECT_EQ(back.state, m.state);
  EXPECT_EQ(back.cause, m.cause);
  EXPECT_EQ(back.laps, m.laps);

  codrive_msgs_msg_dds__MissionState_ sample{};
  DdsType<sim::MissionStateMessage>::toDds(m, kConvertClock, scratch, sample);
  EXPECT_EQ(sample.state, codrive_msgs_msg_dds__MissionState_Constants_EMERGENCY);
  sample.state = 5;
  sim::MissionStateMessage out;
  EXPECT_FALSE(DdsType<sim::MissionStateMessage>::fromDds(sample, kConvertClock, out));
  sample.state = codrive_msgs_msg_dds__MissionState_Constants_READY;
  sample.cause = nullptr;  // a null string reads as ""
  ASSERT_TRUE(DdsType<sim::MissionStateMessage>::fromDds(sample, kConvertClock, out));
  EXPECT_EQ(out.cause, "");
}

TEST(DdsConvert, EnumeratorsHaveNames) {
  EXPECT_STREQ(toString(sim::ActuatorProfile::kAckermann), "ackermann");
  EXPECT_STREQ(toString(sim::MissionCommand::kStop), "stop");
  EXPECT_STREQ(toString(sim::MissionState::kFinished), "finished");
}

}  // namespace
}  // namespace codrive::dds
