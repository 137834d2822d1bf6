// Identification on the planning model itself: its logs satisfy the model exactly, so every
// fitted parameter must come back (here with axles made different front and rear, and every
// value away from the starting point the fit is given), whatever the logger's rate.
#include <gtest/gtest.h>

#include "identify/identify.hpp"
#include "identify/maneuvers.hpp"
#include "identify/model_plant.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {
namespace {

model::VehicleParams bundled() { return model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml"); }

model::VehicleParams truth() {
  model::VehicleParams p = bundled();
  p.tyre_front = {11.0, 1.45, 1.50};
  p.tyre_rear = {13.5, 1.30, 1.70};
  p.lift_coeff_ns2pm2 = 2.3;
  p.drag_coeff_ns2pm2 = 0.8;
  p.rolling_resistance_n = 150.0;
  p.yaw_inertia_kgm2 = 95.0;
  return p;
}

const ParameterEstimate& estimateOf(const ModelFit& fit, const std::string& name) {
  for (const ParameterEstimate& e : fit.parameters)
    if (e.name == name) return e;
  throw std::runtime_error("no parameter " + name);
}

/// The fit logs at `log_rate_hz`, or (0) at 100 Hz and 1 kHz in turn: logs of different rates
/// and lengths fitted together.
void expectRecovered(double log_rate_hz) {
  const model::VehicleParams p = truth();
  ModelPlant plant(p);
  std::vector<DriveLog> fit_logs = driveFitManeuvers(plant, log_rate_hz > 0.0 ? log_rate_hz : 100.0);
  if (log_rate_hz == 0.0) {
    const std::vector<DriveLog> fast = driveFitManeuvers(plant, 1000.0);
    for (std::size_t i = 1; i < fit_logs.size(); i += 2) fit_logs[i] = fast[i];
  }
  const DriveLog held_back = driveValidationManeuver(plant, log_rate_hz > 0.0 ? log_rate_hz : 1000.0);
  const Identification id = identifyPlanningModel(fit_logs, held_back, bundled());
  const std::pair<const char*, double> expected[] = {
      {"tyre.front.pacejka_b_1", 11.0}, {"tyre.front.pacejka_c_1", 1.45}, {"tyre.front.pacejka_d_1", 1.50},
      {"tyre.rear.pacejka_b_1", 13.5},  {"tyre.rear.pacejka_c_1", 1.30},  {"tyre.rear.pacejka_d_1", 1.70},
      {"aero.lift_coeff_ns2pm2", 2.3},  {"aero.drag_coeff_ns2pm2", 0.8},  {"aero.rolling_resistance_n", 150.0},
      {"chassis.yaw_inertia_kgm2", 95.0}};
  for (const auto& [name, value] : expected) {
    const ParameterEstimate& e = estimateOf(id.fit, name);
    EXPECT_TRUE(e.identified) << name << ": " << e.reason;
    EXPECT_NEAR(e.value, value, 0.01 * value) << name << " at " << log_rate_hz << " Hz";
    EXPECT_LE(std::abs(e.value - value), std::max(e.ci95_half, 1e-3 * value)) << name << " inside its interval";
  }
  // the true model predicts its own held-back slalom (up to the logger's sampling of the inputs)
  ASSERT_TRUE(id.validation.available);
  EXPECT_LT(id.validation.identified.r_rms_radps, 0.01);
  EXPECT_LT(id.validation.identified.vy_rms_mps, 0.01);
  EXPECT_FALSE(id.validation.worseThanNominal());
}

TEST(IdentifyOnPlanningModel, RecoversEveryParameterWithin1PercentAt200Hz) { expectRecovered(200.0); }
TEST(IdentifyOnPlanningModel, RecoversEveryParameterWithin1PercentAt100Hz) { expectRecovered(100.0); }
TEST(IdentifyOnPlanningModel, RecoversEveryParameterWithin1PercentAt1kHz) { expectRecovered(1000.0); }
TEST(IdentifyOnPlanningModel, RecoversEveryParameterWithin1PercentFromMixedRates) { expectRecovered(0.0); }

/// Small steering never reaches the tyres' peak: with sensor noise B, C and D cannot be told
/// apart, so each axle keeps its starting values (all three together) instead of wandering.
TEST(IdentifyOnPlanningModel, UnsaturatedTyresKeepTheirStartingValues) {
  const model::VehicleParams p = truth();
  ModelPlant plant(p);
  const model::VehicleParams start = bundled();
  DriveLog sine = driveSineSteer(plant, 14.0);
  unsigned state = 12345u;  // IMU and gyro noise of the bundled sensors, deterministic
  const auto noise = [&state](double sigma) {
    state = state * 1664525u + 1013904223u;
    return sigma * (2.0 * (state >> 8) / double(1u << 24) - 1.0) * 1.732;
  };
  for (LogSample& s : sine.rows) {
    s.ay_mps2 += noise(0.2);
    s.r_radps += noise(0.01);
  }
  const ModelFit fit = fitPlanningModel({sine, driveCoastDown(plant)}, start);
  for (const ParameterEstimate& e : fit.parameters) {
    if (e.name.rfind("tyre.", 0) != 0) continue;
    EXPECT_FALSE(e.identified) << e.name;
    EXPECT_FALSE(e.reason.empty()) << e.name;
    EXPECT_EQ(e.ci95_half, 0.0) << e.name;
  }
  EXPECT_EQ(fit.params.tyre_front.b_1, start.tyre_front.b_1);
  EXPECT_EQ(fit.params.tyre_rear.d_1, start.tyre_rear.d_1);
  EXPECT_NEAR(fit.params.drag_coeff_ns2pm2, 0.8, 1e-3) << "the coast-down still gives the resistances";
  EXPECT_NEAR(fit.params.rolling_resistance_n, 150.0, 0.1);
}

/// A log without a_x cannot give drag and rolling resistance: they keep their values, with the
/// reason; the lateral parameters are still fitted from r and v_y.
TEST(IdentifyOnPlanningModel, MissingSignalsLeaveTheirParametersNotIdentified) {
  const model::VehicleParams p = truth();
  ModelPlant plant(p);
  std::vector<DriveLog> logs = driveFitManeuvers(plant);
  for (DriveLog& l : logs) {
    l.channels.ax = false;
    l.channels.ay = false;
  }
  const ModelFit fit = fitPlanningModel(logs, bundled());
  EXPECT_FALSE(estimateOf(fit, "aero.drag_coeff_ns2pm2").identified);
  EXPECT_NE(estimateOf(fit, "aero.drag_coeff_ns2pm2").reason.find("a_x"), std::string::npos);
  EXPECT_EQ(fit.params.drag_coeff_ns2pm2, bundled().drag_coeff_ns2pm2);
  EXPECT_TRUE(estimateOf(fit, "tyre.front.pacejka_d_1").identified);
  EXPECT_NEAR(fit.params.tyre_front.d_1, 1.50, 0.015);
}

}  // namespace
}  // namespace codrive::identify
