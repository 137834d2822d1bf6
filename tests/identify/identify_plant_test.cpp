// Identification on the bundled four-wheel plant: the identified planning model predicts the
// held-back slalom better than the planning model with the plant's nominal figures copied in.
#include <gtest/gtest.h>

#include <chrono>

#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::identify {
namespace {

const std::string kVehicle = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

Identification identifyBundled() {
  const model::VehicleParams base = model::loadVehicleParams(kVehicle);
  const sim::CarParams car = sim::loadCarParams(kVehicle);
  CarPlant plant(car, {base.wheel_radius_m, base.track_width_m});
  return identifyFromManeuvers(plant, base, nominalPlanningModel(base, car));
}

TEST(IdentifyOnFourWheelPlant, BeatsTheNominalModelOnTheHeldBackManeuver) {
  const auto t0 = std::chrono::steady_clock::now();
  const Identification id = identifyBundled();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const ParameterEstimate& e : id.fit.parameters)
    std::cout << e.name << " = " << e.value << " +- " << e.ci95_half << (e.identified ? "" : " (kept)") << "\n";
  for (const FitResidual& r : id.fit.residuals)
    std::cout << r.source << ": rows " << r.rows << " lat " << r.lateral_rms_n << " N, yaw " << r.yaw_rms_nm
              << " N m, lon " << r.longitudinal_rms_n << " N\n";
  std::cout << "LM " << toString(id.fit.lm_status) << " after " << id.fit.lm_iterations << " iterations\n";
  ASSERT_TRUE(id.validation.available);
  const Validation& v = id.validation;
  std::cout << "validation " << v.source << ": identified vy " << v.identified.vy_rms_mps << " r "
            << v.identified.r_rms_radps << "; nominal vy " << v.nominal.vy_rms_mps << " r " << v.nominal.r_rms_radps
            << " (" << wall_s << " s)\n";
  EXPECT_TRUE(v.identified.finite);
  EXPECT_LT(v.identified.vy_rms_mps, v.nominal.vy_rms_mps);
  EXPECT_LT(v.identified.r_rms_radps, v.nominal.r_rms_radps);
}

}  // namespace
}  // namespace codrive::identify
