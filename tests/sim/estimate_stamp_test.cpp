// The latency the estimate's stamp does not show (sim.delays.sensors_unstamped_s): the estimator
// stamps each estimate with the true sample time plus it, and the baseline predicts from the
// stamp to when its plan acts.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/closed_loop/car_loop.hpp"
#include "sim/closed_loop/components/mpc_component.hpp"

namespace codrive::sim {
namespace {

const std::string kVehicleFile = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

RaceSetup race(const std::string& stack) {
  RaceInputs in;
  in.track_file = std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv";
  in.vehicle_file = kVehicleFile;
  in.mpc_file = std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml";
  in.tro_file = std::string(CODRIVE_DATA_DIR) + "/config/tro.yaml";
  in.stack = stack;
  RaceSetup r = prepareRace(in);
  r.mpc.sqp.time_limit_s = 1.0;  // no wall-clock cut-offs: runs compare bit for bit
  return r;
}

const RaceSetup& preparedRace(const std::string& stack) {
  static const RaceSetup full = race("full");
  static const RaceSetup baseline = race("baseline");
  return stack == "full" ? full : baseline;
}

TEST(EstimateStamp, TheBaselinePredictsFromTheEstimatesStamp) {
  const RaceSetup& r = preparedRace("baseline");
  planning::MpcSettings settings = r.mpc;
  settings.torque_vectoring = false;
  ASSERT_DOUBLE_EQ(settings.computation_delay_s, 0.005) << "the stack's own figure (mpc.yaml)";
  // the car on its line at speed, the same state stamped at two ages; near the start, where
  // the MPC's projection is warm-started
  int i = 0;
  while (r.line.s_m[i] < 15.0) ++i;
  const double s_line = r.line.s_m[i];
  const Eigen::Vector2d at = r.track->toCartesian(s_line, r.line.x[i](model::X::kN));
  VehicleState x;
  x.x_m = at.x();
  x.y_m = at.y();
  x.psi_rad = r.track->heading(s_line) + r.line.x[i](model::X::kMu);
  x.vx_mps = r.line.x[i](model::X::kVx);
  x.vy_mps = r.line.x[i](model::X::kVy);
  x.r_radps = r.line.x[i](model::X::kR);
  x.delta_rad = r.line.x[i](model::X::kDelta);
  ASSERT_GT(x.vx_mps, 8.0);
  const double t_s = 1.0;
  auto advance_m = [&](double age_s) {
    Link<VehicleState> estimate(0.0, 2);
    Link<PlanMessage> plan(0.0, 2);
    MpcComponent mpc(r.vehicle, settings, r.line, r.track, estimate, plan,
                     LatencyPrediction{true, settings.computation_delay_s});
    VehicleState e = x;
    e.t_s = t_s - age_s;
    estimate.send(t_s, e);
    mpc.step(t_s);
    const PlanMessage& m = *plan.lastSent();
    // the plan starts when it acts, from the state predicted from the stamp to then
    EXPECT_NEAR(m.targets.t_s.front(), t_s + settings.computation_delay_s, 1e-12);
    return m.plan_s_m.front() - m.s_m;
  };
  const double from_old = advance_m(0.010);  // 10 ms + 5 ms of prediction
  const double from_new = advance_m(0.0);    // 5 ms
  EXPECT_NEAR(from_old, x.vx_mps * 0.015, 0.02 * x.vx_mps * 0.015);
  EXPECT_NEAR(from_new, x.vx_mps * 0.005, 0.02 * x.vx_mps * 0.005);
}

}  // namespace
}  // namespace codrive::sim
