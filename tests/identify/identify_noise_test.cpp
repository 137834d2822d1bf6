// Identification on the bundled four-wheel plant with its estimator in the loop (noise, bias,
// lag, the latency the stamp cannot see), against the same manoeuvres without noise. The seeds
// here are not the ones the method and its defaults were developed on (1-20, 101-120, 401-420).
#include <gtest/gtest.h>

#include <map>

#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::identify {
namespace {

const std::string kVehicle = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

/// Identifies on the bundled plant; every estimator noise and bias times `noise_scale`.
Identification identifyWith(bool noise, std::uint64_t seed, double noise_scale = 1.0) {
  const model::VehicleParams base = model::loadVehicleParams(kVehicle);
  sim::CarParams car = sim::loadCarParams(kVehicle);
  sim::SensorParams& s = car.sensors;
  for (double* sigma : {&s.noise_pos_m, &s.noise_yaw_rad, &s.noise_vel_mps, &s.noise_yaw_rate_radps, &s.noise_acc_mps2,
                        &s.noise_delta_rad, &s.noise_ddelta_radps, &s.noise_omega_radps, &s.vx_bias_sigma_mps,
                        &s.vy_bias_sigma_mps})
    *sigma *= noise_scale;
  CarPlant plant(car, {base.wheel_radius_m, base.track_width_m}, EstimatorSetup{noise, seed});
  FitSettings settings;
  settings.threads = 2;
  return identifyFromManeuvers(plant, base, settings);
}

const Identification& noiseFree() {
  static const Identification id = identifyWith(false, 1);
  return id;
}

TEST(IdentifyWithEstimator, NoiseFreeFitIdentifiesEveryParameter) {
  for (const ParameterEstimate& e : noiseFree().fit.parameters) {
    EXPECT_TRUE(e.identified) << e.name << ": " << e.reason;
    EXPECT_FALSE(e.at_bound) << e.name;
    std::cout << e.name << " = " << e.value << " +- " << e.ci95_half << "\n";
  }
}

TEST(IdentifyWithEstimator, ThreeSeedsAgreeWithTheNoiseFreeFitWithin5Percent) {
  for (std::uint64_t seed : {601u, 602u, 603u}) {
    const Identification id = identifyWith(true, seed);
    ASSERT_TRUE(id.fit.ok()) << seed;
    for (std::size_t i = 0; i < id.fit.parameters.size(); ++i) {
      const ParameterEstimate& e = id.fit.parameters[i];
      const double reference = noiseFree().fit.parameters[i].value;
      EXPECT_TRUE(e.identified) << e.name << " seed " << seed << ": " << e.reason;
      EXPECT_NEAR(e.value, reference, 0.05 * std::abs(reference)) << e.name << " seed " << seed;
      EXPECT_LT(e.ci95_half, 0.10 * std::abs(e.value)) << e.name << " seed " << seed;
    }
  }
}

/// Three times every noise and bias: a parameter is within 10 % of the noise-free fit, or it is
/// not identified (kept, with the reason); never a confident wrong value.
TEST(IdentifyWithEstimator, TripleNoiseIsWithin10PercentOrRefused) {
  for (std::uint64_t seed : {701u, 702u, 703u}) {
    const Identification id = identifyWith(true, seed, 3.0);
    ASSERT_TRUE(id.fit.ok()) << seed;
    for (std::size_t i = 0; i < id.fit.parameters.size(); ++i) {
      const ParameterEstimate& e = id.fit.parameters[i];
      const double reference = noiseFree().fit.parameters[i].value;
      if (!e.identified) {
        EXPECT_FALSE(e.reason.empty()) << e.name;
        continue;
      }
      EXPECT_NEAR(e.value, reference, 0.10 * std::abs(reference)) << e.name << " seed " << seed;
    }
  }
}

/// The intervals are honest: over 20 seeds the noise-free value lies outside a parameter's
/// ci95 at most twice.
TEST(IdentifyWithEstimator, IntervalsCoverTheNoiseFreeValue) {
  std::map<std::string, int> outside;
  for (std::uint64_t seed = 501; seed <= 520; ++seed) {
    const Identification id = identifyWith(true, seed);
    for (std::size_t i = 0; i < id.fit.parameters.size(); ++i) {
      const ParameterEstimate& e = id.fit.parameters[i];
      const double reference = noiseFree().fit.parameters[i].value;
      if (!e.identified || std::abs(e.value - reference) > e.ci95_half) ++outside[e.name];
    }
  }
  for (const ParameterEstimate& e : noiseFree().fit.parameters) {
    EXPECT_LE(outside[e.name], 2) << e.name;
    std::cout << e.name << ": outside its ci95 in " << outside[e.name] << " of 20\n";
  }
}

}  // namespace
}  // namespace codrive::identify
