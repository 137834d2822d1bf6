// Identification on the planning model itself: its logs satisfy the fitted equations exactly,
// so every fitted parameter must come back (here with axles made different front and rear,
// and every value away from the starting point the fit is given).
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

double valueOf(const ModelFit& fit, const std::string& name) {
  for (const ParameterEstimate& e : fit.parameters)
    if (e.name == name) return e.value;
  ADD_FAILURE() << "no parameter " << name;
  return 0.0;
}

TEST(IdentifyOnPlanningModel, RecoversEveryParameterWithin2Percent) {
  const model::VehicleParams p = truth();
  ModelPlant plant(p);
  const Identification id = identifyFromManeuvers(plant, bundled(), p);
  const std::pair<const char*, double> expected[] = {
      {"tyre.front.pacejka_b_1", 11.0}, {"tyre.front.pacejka_c_1", 1.45}, {"tyre.front.pacejka_d_1", 1.50},
      {"tyre.rear.pacejka_b_1", 13.5},  {"tyre.rear.pacejka_c_1", 1.30},  {"tyre.rear.pacejka_d_1", 1.70},
      {"aero.lift_coeff_ns2pm2", 2.3},  {"aero.drag_coeff_ns2pm2", 0.8},  {"aero.rolling_resistance_n", 150.0},
      {"chassis.yaw_inertia_kgm2", 95.0}};
  for (const auto& [name, value] : expected) EXPECT_NEAR(valueOf(id.fit, name), value, 0.02 * value) << name;
  for (const ParameterEstimate& e : id.fit.parameters) {
    EXPECT_TRUE(e.identified) << e.name;
    EXPECT_LE(std::abs(e.value - valueOf(id.fit, e.name)), e.ci95_half + 1e-12);
    std::cout << e.name << " = " << e.value << " +- " << e.ci95_half << "\n";
  }
  // The true model predicts its own held-back slalom (up to the torque conversion's rounding).
  ASSERT_TRUE(id.validation.available);
  EXPECT_LT(id.validation.identified.r_rms_radps, 0.01);
  EXPECT_LT(id.validation.identified.vy_rms_mps, 0.01);
  for (const FitResidual& r : id.fit.residuals)
    std::cout << r.source << ": rows " << r.rows << " lat " << r.lateral_rms_n << " N, yaw " << r.yaw_rms_nm
              << " N m, lon " << r.longitudinal_rms_n << " N\n";
}

/// Small steering never reaches the tyres' peak: with sensor noise B, C and D cannot be told
/// apart, so each axle keeps its starting values (all three together) instead of wandering.
TEST(IdentifyOnPlanningModel, UnsaturatedTyresKeepTheirStartingValues) {
  const model::VehicleParams p = truth();
  ModelPlant plant(p);
  const model::VehicleParams start = bundled();
  DriveLog sine = driveSineSteer(plant, 14.0);
  unsigned state = 12345u;  // IMU noise of the bundled sensors (0.2 m/s^2), deterministic
  for (LogSample& s : sine.rows) {
    state = state * 1664525u + 1013904223u;
    s.ay_mps2 += 0.2 * (2.0 * (state >> 8) / double(1u << 24) - 1.0) * 1.732;
  }
  const ModelFit fit = fitPlanningModel({sine, driveCoastDown(plant)}, start);
  for (const ParameterEstimate& e : fit.parameters) {
    if (e.name.rfind("tyre.", 0) != 0) continue;
    EXPECT_FALSE(e.identified) << e.name;
    EXPECT_EQ(e.ci95_half, 0.0) << e.name;
  }
  EXPECT_EQ(fit.params.tyre_front.b_1, start.tyre_front.b_1);
  EXPECT_EQ(fit.params.tyre_rear.d_1, start.tyre_rear.d_1);
  EXPECT_NEAR(fit.params.drag_coeff_ns2pm2, 0.8, 1e-6) << "the coast-down still gives the resistances";
  EXPECT_NEAR(fit.params.rolling_resistance_n, 150.0, 1e-3);
}

}  // namespace
}  // namespace codrive::identify
