// The quasi-steady-state speed profile: analytic cornering speed and straight-line limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/speed_profile.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

TEST(SpeedProfile, CircleCorneringSpeedBalancesGripAndDownforce) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const double radius = 15.0;
  const SpeedProfile sp = centreLineSpeedProfile(p, circleSamples(radius, 2.0, 2.0, 0.5), 1e9);
  const double grip = p.ellipse_lambda * std::min(p.tyre_front.d_1, p.tyre_rear.d_1);
  // v^2 / R = grip (g + C_l v^2 / m)
  const double v = std::sqrt(grip * 9.81 / (1.0 / radius - grip * p.lift_coeff_ns2pm2 / p.mass_kg));
  for (double vk : sp.vx_mps) EXPECT_NEAR(vk, v, 1e-9);
  EXPECT_NEAR(sp.lap_time_s, 2.0 * M_PI * radius / v, 1e-9);
}

TEST(SpeedProfile, SpeedLimitCaps) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const SpeedProfile sp = centreLineSpeedProfile(p, circleSamples(200.0, 2.0, 2.0, 0.5), 12.0);
  for (double vk : sp.vx_mps) EXPECT_NEAR(vk, 12.0, 1e-9);
}

TEST(SpeedProfile, TopSpeedWherePowerMeetsDrag) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const SpeedProfile sp = centreLineSpeedProfile(p, circleSamples(1e5, 2.0, 2.0, 5.0), 1e9);
  const double v = sp.vx_mps.front();
  EXPECT_NEAR(p.power_max_w / v, p.rolling_resistance_n + p.drag_coeff_ns2pm2 * v * v, 1.0);
}

}  // namespace
}  // namespace codrive::planning
