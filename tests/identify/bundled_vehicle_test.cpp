// The bundled vehicle's planning sections are what `codrive identify` finds on its plant with
// the estimator in the loop (seed 1), as scripts/identify_bundled.sh regenerates them.
// NOTE: this holds once scripts/identify_bundled.sh has been run on config/vehicle.yaml (it is
// run whenever the plant section or the identification changes); until then it fails by design.
#include <gtest/gtest.h>

#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::identify {
namespace {

TEST(BundledVehicle, PlanningSectionsAreTheIdentifiedOnes) {
  const std::string path = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";
  const model::VehicleParams bundled = model::loadVehicleParams(path);
  const sim::CarParams car = sim::loadCarParams(path);
  // as codrive identify drives it by default: noise on, seed 1
  CarPlant plant(car, {bundled.wheel_radius_m, bundled.track_width_m}, EstimatorSetup{});
  FitSettings settings;
  settings.threads = 2;
  const Identification id = identifyFromManeuvers(plant, bundled, settings);
  const model::VehicleParams& p = id.fit.params;
  const std::pair<double, double> pairs[] = {
      {p.tyre_front.b_1, bundled.tyre_front.b_1}, {p.tyre_front.c_1, bundled.tyre_front.c_1},
      {p.tyre_front.d_1, bundled.tyre_front.d_1}, {p.tyre_rear.b_1, bundled.tyre_rear.b_1},
      {p.tyre_rear.c_1, bundled.tyre_rear.c_1},   {p.tyre_rear.d_1, bundled.tyre_rear.d_1},
      {p.lift_coeff_ns2pm2, bundled.lift_coeff_ns2pm2}, {p.yaw_inertia_kgm2, bundled.yaw_inertia_kgm2},
      {p.drag_coeff_ns2pm2, bundled.drag_coeff_ns2pm2}, {p.rolling_resistance_n, bundled.rolling_resistance_n}};
  for (std::size_t i = 0; i < std::size(pairs); ++i)
    EXPECT_NEAR(pairs[i].first, pairs[i].second, 1e-3 * std::abs(pairs[i].second))
        << id.fit.parameters[i].name << " (run scripts/identify_bundled.sh after changing the plant)";
  for (const ParameterEstimate& e : id.fit.parameters) EXPECT_TRUE(e.identified) << e.name << ": " << e.reason;
}

}  // namespace
}  // namespace codrive::identify
