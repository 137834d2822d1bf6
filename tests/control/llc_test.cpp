// The full and the baseline LLC on a simple plant: tracking, fallback stop, baseline formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "control/baseline_llc.hpp"
#include "control/llc.hpp"
#include "control/torque_allocator.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::control {
namespace {

/// A trajectory from t0 over the MPC horizon (40 steps of 37.5 ms) with constant targets.
TargetTrajectory constantTargets(double t0, double ax, double v0, double r, double delta,
                                 double fm = 0.0) {
  TargetTrajectory tr;
  for (int k = 0; k <= 40; ++k) {
    const double t = t0 + 0.0375 * k;
    tr.t_s.push_back(t);
    tr.ax_mps2.push_back(ax);
    tr.vx_mps.push_back(v0 + ax * (t - t0));
    tr.r_radps.push_back(r);
    tr.delta_rad.push_back(delta);
    tr.ddelta_radps.push_back(0.0);
    tr.fm_n.push_back(fm);
    tr.mtv_nm.push_back(0.0);
  }
  return tr;
}

/// The bundled tuning and car, as the closed loop runs them.
const LlcGains& fullGains() { return testing::bundledLlcConfig().full; }
const BaselineLlcGains& baselineGains() { return testing::bundledLlcConfig().baseline; }
const LlcVehicle kBundledCar = testing::bundledLlcVehicle();

/// Chassis that only moves forward and yaws: longitudinal forces from the wheel torques, yaw
/// from their moment, 25 kg heavier than the controller believes and with twice the drag.
struct SimplePlant {
  LlcVehicle truth = kBundledCar;
  double yaw_inertia_kgm2 = 110.0;
  VehicleState state;
  SimplePlant() {
    truth.mass_kg = kBundledCar.mass_kg + 25.0;
    truth.drag_coeff_ns2pm2 = 2.0 * kBundledCar.drag_coeff_ns2pm2;
  }
  void apply(const ActuatorCommand& cmd, double dt) {
    const WheelArray& t = cmd.torque_nm;
    const double v = state.vx_mps;
    const double roll = v > 0.0 ? truth.rolling_resistance_n : 0.0;
    const double force = (t[0] + t[1] + t[2] + t[3]) / truth.wheel_radius_m -
                         truth.drag_coeff_ns2pm2 * v * v - roll;
    state.ax_mps2 = force / truth.equivalentMass_kg();
    const double moment = wheelYawMoment_nm(t, 0.0, truth.geometry(), truth.wheel_radius_m);
    state.r_radps += dt * moment / yaw_inertia_kgm2;
    state.vx_mps = std::max(0.0, v + dt * state.ax_mps2);
    state.delta_rad = cmd.steering_rad;  // ideal steering
    state.ay_mps2 = state.vx_mps * state.r_radps;
    for (double& w : state.omega_radps) w = state.vx_mps / truth.wheel_radius_m;
  }
};

TEST(Llc, TracksAccelerationAndYawRateDespiteMismatch) {
  Llc llc(fullGains(), kBundledCar);
  SimplePlant plant;
  plant.state.vx_mps = 8.0;
  const double dt = 0.005;
  double t = 0.0;
  for (int k = 0; k < 400; ++k, t += dt) {
    if (k % 5 == 0) {
      ASSERT_TRUE(llc.setTrajectory(constantTargets(t, 2.0, 8.0, 0.3, 0.0)));
    }
    plant.state.t_s = t;  // measured now
    plant.apply(llc.step(t, plant.state), dt);
    ASSERT_FALSE(llc.diagnostics().fallback);
  }
  // The unknown extra drag grows with speed, a ramp disturbance for the PI: its steady lag is
  // (d drag / dt) R / K_I = dC_d 2 v a R / K_I (0.034 m/s^2 at v = 12 m/s with the bundled car).
  const double extra_drag = plant.truth.drag_coeff_ns2pm2 - kBundledCar.drag_coeff_ns2pm2;
  const double ramp_lag =
      extra_drag * 2.0 * plant.state.vx_mps * 2.0 * kBundledCar.wheel_radius_m / fullGains().acceleration.ki_nm_per_mps;
  EXPECT_NEAR(plant.state.ax_mps2, 2.0 - ramp_lag, 0.01);
  EXPECT_NEAR(plant.state.r_radps, 0.3, 0.005);
  const LlcDiagnostics& d = llc.diagnostics();
  EXPECT_GT(d.integral_nm, 0.0);  // the integrator carries the unknown mass and drag
  EXPECT_NEAR(d.total_torque_nm, d.total_torque_demand_nm, 1e-9);
  EXPECT_FALSE(d.wheel_limited);
}

TEST(Llc, StopsInAControlledWayWhenTrajectoriesStop) {
  Llc llc(fullGains(), kBundledCar);
  SimplePlant plant;
  plant.state.vx_mps = 15.0;
  const double dt = 0.005;
  ASSERT_TRUE(llc.setTrajectory(constantTargets(0.0, 0.0, 15.0, 0.0, 0.0)));
  double t = 0.0, v_at_fallback = -1.0, t_at_fallback = 0.0;
  for (int k = 0; k < 2400; ++k, t += dt) {  // 12 s, no new trajectory after the first
    plant.state.t_s = t - 0.005;  // estimates of the age the delay shift is tuned for
    plant.apply(llc.step(t, plant.state), dt);
    if (llc.diagnostics().fallback && v_at_fallback < 0.0) {
      v_at_fallback = plant.state.vx_mps;
      t_at_fallback = t;
    }
    if (t > t_at_fallback + 1.0 && v_at_fallback > 0.0 && t < t_at_fallback + 1.005) {
      EXPECT_NEAR(plant.state.ax_mps2, -fullGains().sampler.fallback_decel_mps2, 0.2);  // the configured slow-down
    }
  }
  EXPECT_NEAR(t_at_fallback, 1.5 - fullGains().sampler.delay_shift_s, 0.006);  // trajectory end minus the delay shift
  EXPECT_GT(v_at_fallback, 14.0);
  EXPECT_LT(plant.state.vx_mps, 0.05);
  for (double torque : llc.step(t, plant.state).torque_nm) EXPECT_TRUE(std::isfinite(torque));
}

TEST(Llc, SteeringCommandIsTheCompensatedTarget) {
  Llc llc(fullGains(), kBundledCar);
  ASSERT_TRUE(llc.setTrajectory(constantTargets(0.0, 0.0, 10.0, 0.0, 0.2)));
  VehicleState s;
  s.vx_mps = 10.0;
  s.delta_rad = 0.1;
  s.ddelta_radps = 0.5;
  const ActuatorCommand cmd = llc.step(0.0, s);
  const SteeringCompensatorParams& k = fullGains().steering;
  EXPECT_NEAR(cmd.steering_rad, 0.2 + k.kp_1 * 0.1 + k.kd_s * (0.0 - 0.5), 1e-12);
}

TEST(Llc, SurvivesGarbageState) {
  Llc llc(fullGains(), kBundledCar);
  VehicleState s;
  s.vx_mps = NAN;
  s.ax_mps2 = INFINITY;
  s.omega_radps = {NAN, 1.0, 1.0, 1.0};
  const ActuatorCommand cmd = llc.step(0.0, s);
  for (double torque : cmd.torque_nm) EXPECT_TRUE(std::isfinite(torque));
  EXPECT_TRUE(std::isfinite(cmd.steering_rad));
}

TEST(BaselineLlc, YawTargetFromTheUndersteerFormula) {
  BaselineLlcGains gains = baselineGains();
  gains.understeer_gradient_rads2pm = 0.002;
  BaselineLlc llc(gains, kBundledCar, 0.025);
  ASSERT_TRUE(llc.setTrajectory(constantTargets(0.0, 0.0, 12.0, 0.9, 0.1, 200.0)));
  VehicleState s;
  s.vx_mps = 12.0;
  s.r_radps = 0.5;
  const ActuatorCommand cmd = llc.step(0.0, s);
  const double L = kBundledCar.wheelbase_m();
  const double r_target = 12.0 * 0.1 / (L + 0.002 * 144.0);
  const LlcDiagnostics& d = llc.diagnostics();
  EXPECT_NEAR(d.targets.r_radps, r_target, 1e-12);  // not the planner's 0.9 rad/s
  EXPECT_NEAR(steadyStateYawRate_radps(12.0, 0.1, L, 0.002), r_target, 1e-15);
  EXPECT_NEAR(d.yaw_moment_demand_nm, gains.yaw.kp_nm_per_radps * (r_target - 0.5), 1e-9);
  EXPECT_NEAR(d.yaw_moment_nm, d.yaw_moment_demand_nm, 1e-9);
  EXPECT_DOUBLE_EQ(cmd.steering_rad, 0.1);  // no delay compensation
}

TEST(BaselineLlc, TotalTorqueIsTwiceTheDriveForceTimesRadius) {
  BaselineLlc llc(baselineGains(), kBundledCar, 0.025);
  ASSERT_TRUE(llc.setTrajectory(constantTargets(0.0, 3.0, 10.0, 0.0, 0.0, 900.0)));
  VehicleState s;
  s.vx_mps = 10.0;
  s.ax_mps2 = -1.0;  // measured acceleration is ignored: no tracking
  const ActuatorCommand cmd = llc.step(0.0, s);
  const WheelArray& t = cmd.torque_nm;
  EXPECT_NEAR(t[0] + t[1] + t[2] + t[3], 2.0 * 900.0 * kBundledCar.wheel_radius_m, 1e-9);
  s.ax_mps2 = 5.0;
  const ActuatorCommand again = llc.step(0.005, s);
  EXPECT_NEAR(again.torque_nm[0] + again.torque_nm[1] + again.torque_nm[2] + again.torque_nm[3],
              2.0 * 900.0 * kBundledCar.wheel_radius_m, 1e-9);
}

TEST(BaselineLlc, HoldsTheFirstInputUntilTheNextTrajectory) {
  // steering ramps at 1 rad/s, force at 4000 N/s: the command is the plan one MPC period
  // (25 ms) after its first sample, held at every tick, neither up-sampled nor shifted
  TargetTrajectory tr = constantTargets(1.0, 0.0, 10.0, 0.0, 0.0, 0.0);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    tr.delta_rad[k] = 0.1 + 1.0 * (tr.t_s[k] - 1.0);
    tr.fm_n[k] = 400.0 + 4000.0 * (tr.t_s[k] - 1.0);
  }
  BaselineLlc llc(baselineGains(), kBundledCar, 0.025);
  ASSERT_TRUE(llc.setTrajectory(tr));
  VehicleState s;
  s.vx_mps = 10.0;
  for (double t : {1.0, 1.005, 1.02, 1.3}) {
    const ActuatorCommand cmd = llc.step(t, s);
    EXPECT_NEAR(cmd.steering_rad, 0.125, 1e-12) << t;
    EXPECT_NEAR(llc.diagnostics().targets.fm_n, 500.0, 1e-9) << t;
    EXPECT_FALSE(llc.diagnostics().fallback);
  }
  // past the trajectory's end: the slow-down
  llc.step(1.0 + 0.0375 * 40 + 0.01, s);
  EXPECT_TRUE(llc.diagnostics().fallback);
}

TEST(BaselineLlc, SlowsDownWithoutTrajectory) {
  BaselineLlc llc(baselineGains(), kBundledCar, 0.025);
  VehicleState s;
  s.vx_mps = 10.0;
  const ActuatorCommand cmd = llc.step(0.0, s);
  EXPECT_TRUE(llc.diagnostics().fallback);
  const double total = cmd.torque_nm[0] + cmd.torque_nm[1] + cmd.torque_nm[2] + cmd.torque_nm[3];
  EXPECT_NEAR(total, kBundledCar.equivalentMass_kg() * -baselineGains().sampler.fallback_decel_mps2 * kBundledCar.wheel_radius_m, 1e-9);
}

}  // namespace
}  // namespace codrive::control

namespace codrive::control {
namespace {

TEST(YawGainSchedule, KeepsTheGainTimesLoopDelayConstantAndNeverExceedsTheTunedGain) {
  const YawRateControllerParams p{5000.0};
  const YawGainSchedule s{true, 0.018, 0.008, 17.0};
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, 0.010, 10.0), 5000.0);  // the reference delay
  EXPECT_NEAR(scheduledYawGain_nm_per_radps(p, s, 0.025, 10.0), 5000.0 * 0.018 / 0.033, 1e-9);
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, 0.002, 10.0), 5000.0);  // capped
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, std::nan(""), 10.0), 5000.0);
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, YawGainSchedule{}, 0.1, 30.0), 5000.0) << "off: fixed gain";
}

TEST(YawGainSchedule, FallsAsOneOverSpeedAboveItsSpeed) {
  const YawRateControllerParams p{5000.0};
  const YawGainSchedule s{true, 0.018, 0.008, 17.0};
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, 0.010, 17.0), 5000.0);
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, 0.010, 34.0), 2500.0);
  EXPECT_NEAR(scheduledYawGain_nm_per_radps(p, s, 0.025, 34.0), 2500.0 * 0.018 / 0.033, 1e-9) << "both at once";
  EXPECT_DOUBLE_EQ(scheduledYawGain_nm_per_radps(p, s, 0.010, std::nan("")), 5000.0);
  const LlcGains& g = testing::bundledLlcConfig().full;
  EXPECT_GT(g.yaw_schedule.full_gain_below_mps, 10.0) << "the full gain through the corners";
}

TEST(YawGainSchedule, AnOlderEstimateGivesASmallerYawMoment) {
  LlcGains g = testing::bundledLlcConfig().full;
  g.yaw_schedule.enabled = true;  // the full stack's yaw_gain_schedule aid
  const LlcVehicle car = testing::bundledLlcVehicle();
  Llc fresh(g, car);
  Llc stale(g, car);
  ASSERT_TRUE(fresh.setTrajectory(constantTargets(0.0, 0.0, 8.0, 0.3, 0.0)));
  ASSERT_TRUE(stale.setTrajectory(constantTargets(0.0, 0.0, 8.0, 0.3, 0.0)));
  VehicleState est;
  est.vx_mps = 8.0;
  est.t_s = 0.095;  // 5 ms old
  fresh.step(0.1, est);
  est.t_s = 0.075;  // 25 ms old
  stale.step(0.1, est);
  // the gain scales with reference / (actuation + age), never above the tuned one
  const auto gain = [&](double age_s) {
    return std::min(1.0, g.yaw_schedule.reference_delay_s / (g.yaw_schedule.actuation_delay_s + age_s));
  };
  EXPECT_LT(stale.diagnostics().yaw_moment_demand_nm, fresh.diagnostics().yaw_moment_demand_nm);
  EXPECT_NEAR(stale.diagnostics().yaw_moment_demand_nm / fresh.diagnostics().yaw_moment_demand_nm,
              gain(0.025) / gain(0.005), 1e-6);
}

}  // namespace
}  // namespace codrive::control
