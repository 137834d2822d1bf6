// A team's workflow on cars the stack has not met: five plants drawn from the study's ranges are
// identified from the manoeuvres driven with their own estimator in the loop (the chassis weighed:
// mass and axle loads measured), and each is then raced by the full stack planning with its own
// identified model. Five laps on three tracks each: never off the track, and the best lap within
// 4 % of its own TRO bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "identify/vehicle_yaml_patch.hpp"
#include "model/vehicle_params.hpp"
#include "loop/closed_loop.hpp"
#include "support/bundled_race.hpp"
#include "study/perturbation.hpp"
#include "study/study_config.hpp"
#include "support/temp_dir.hpp"

namespace codrive::study {
namespace {

const std::string kRoot = CODRIVE_DATA_DIR;
const std::string kVehicle = kRoot + "/config/vehicle.yaml";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The vehicle file a team would have after identifying `plant`: the bundled file with the
/// weighed chassis and the identified planning values.
std::string identifiedVehicle(const sim::CarParams& plant, std::uint64_t seed, const test::TempDir& dir, int id) {
  model::VehicleParams base = model::loadVehicleParams(kVehicle);
  base.mass_kg = plant.chassis.mass_kg;  // weighed, with the axle loads: measured, not fitted
  base.lf_m = plant.chassis.lf_m;
  base.lr_m = plant.chassis.lr_m;
  identify::CarPlant car(plant, {base.wheel_radius_m, base.track_width_m}, identify::EstimatorSetup{true, seed});
  identify::FitSettings settings;
  settings.threads = 2;
  const identify::Identification result = identify::identifyFromManeuvers(car, base, settings);
  EXPECT_TRUE(result.fit.ok()) << "plant " << id;
  std::map<std::string, double> values = {
      {"chassis.mass_kg", base.mass_kg}, {"chassis.lf_m", base.lf_m}, {"chassis.lr_m", base.lr_m}};
  for (const identify::ParameterEstimate& e : result.fit.parameters) values[e.name] = e.value;
  const std::string path = dir.path("vehicle_" + std::to_string(id) + ".yaml");
  std::ofstream(path) << identify::patchVehicleYaml(readText(kVehicle), values, "identified plant", kVehicle);
  return path;
}

TEST(IdentifiedPlants, FullStackRacesEachOnItsOwnIdentifiedModel) {
  const test::TempDir dir("identified_plants");
  StudyConfig config = loadStudyConfig(kRoot + "/config/study.yaml");
  const sim::CarParams nominal = sim::loadCarParams(kVehicle);
  // the plants this test was written for: the study's first axes (chassis, grip +-10 %, lift,
  // latencies). The wider study's friction (-35 %) and its later axes (tyre shape, actuators, MPC
  // time, estimator errors, ...) are its findings to measure, not identification's: on FSG 2023 a
  // 30 % slower steering servo costs 5 % of lap time, twice the sensor noise 3 %
  const auto first_later = std::find(rangeNames().begin(), rangeNames().end(), "tyre_b_rel_1");
  for (Range& r : config.ranges) {
    if (r.name == "peak_friction_rel_1") r.min = -0.10, r.max = 0.10;
    if (std::find(first_later, rangeNames().end(), r.name) != rangeNames().end())
      r.min = r.max = nominalValue(r.name, nominal);
  }
  for (int id = 0; id < 5; ++id) {
    const RunDraw draw = drawRun(config, 2023, id);
    const sim::CarParams plant = perturbedPlant(nominal, draw, config);
    const std::string vehicle = identifiedVehicle(plant, draw.noise_seed, dir, id);
    for (const char* track : {"fsg2019_cones.csv", "fsg2023_cones.csv", "default_circuit.csv"}) {
      sim::RaceSetup race = sim::prepareRace(testing::raceInputsFor(kRoot + "/data/tracks/" + track, "full", vehicle));
      race.mpc.sqp.time_limit_s = 1.0;  // the outcome must not depend on the machine's load
      sim::LoopOptions opt;
      opt.laps = 5;
      opt.keep_log = false;
      opt.seed = draw.noise_seed;
      const sim::RunSummary s = sim::runOnCar(race, testing::carInputsWith(plant), opt);
      const std::string what = "plant " + std::to_string(id) + " on " + track;
      EXPECT_TRUE(s.completed) << what << ": " << s.failure;
      EXPECT_FALSE(s.left_track) << what << ": " << s.max_abs_n_excess_m << " m off";
      EXPECT_LE(s.best_lap_s, 1.04 * s.tro_lap_time_s) << what;
      std::cout << what << ": best " << s.best_lap_s << " s, TRO " << s.tro_lap_time_s << " s ("
                << 100.0 * (s.best_lap_s / s.tro_lap_time_s - 1.0) << " %), excess " << s.max_abs_n_excess_m
                << " m\n";
    }
  }
}

}  // namespace
}  // namespace codrive::study
