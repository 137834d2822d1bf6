#include "run_settings.hpp"

#include "report/settings_json.hpp"

namespace codrive::app {

nlohmann::json troSettingsJson(const std::string& track_file, const track::ReferencePath& track,
                               const track::TrackOptions& track_options, const std::string& vehicle_file,
                               const model::VehicleParams& vehicle, const std::string& tro_file,
                               const planning::TroSettings& tro, double ds_m, double planning_grip_1) {
  nlohmann::json j;
  j["track"] = report::trackSettingsJson(track_file, track, track_options);
  // the file's planning model under its own keys; the ellipse's share the stack plans with
  // (lambda_1 x planning_grip_1) under its own name
  model::VehicleParams as_in_file = vehicle;
  as_in_file.ellipse_lambda = vehicle.ellipse_lambda / planning_grip_1;
  j["vehicle"] = {{"file", vehicle_file},
                  {"planning", report::vehicleParamsJson(as_in_file)},
                  {"planned_lambda_1", vehicle.ellipse_lambda}};
  j["tro"] = {{"file", tro_file},
              {"values", report::yamlFileJson(tro_file)},
              {"ds_m", ds_m},
              {"vmax_mps", report::finiteOrNull(tro.vmax_mps)},
              {"vx_min_mps", tro.vx_min_mps},
              {"torque_vectoring", tro.torque_vectoring},
              {"planning_grip_1", planning_grip_1},
              {"solver", tro.solver}};
  return j;
}

nlohmann::json runSettingsJson(const sim::RaceSetup& race, const RunOptions& o, sim::PlantKind plant) {
  const std::string& stack = race.stack.name;
  nlohmann::json j = troSettingsJson(trackPath(o.tv), *race.track, race.track_options, vehiclePath(o.tv), race.vehicle,
                                     troConfigPath(o.tro), race.tro_settings, o.ds_m, race.planning_grip_1);
  const std::string mpc_file = mpcConfigPath(o);
  j["mpc"] = {{"file", mpc_file},
              {"values", report::yamlFileJson(mpc_file)},
              {"vmax_mps", report::finiteOrNull(o.tv.vmax_mps)},
              {"torque_vectoring", race.stack.torque_vectoring}};
  if (plant == sim::PlantKind::kCar) {
    const std::string llc_file = llcConfigPath(o);
    j["llc"] = {{"file", llc_file},
                {"values", report::yamlFileJson(llc_file)},
                {"section", race.stack.baseline_llc ? "baseline" : "full"}};
  }
  j["stack"] = report::stackJson(race.stack, race.track_margin_m);
  j["stack"]["file"] = stacksConfigPath(o);
  j["map"] = mapPath(o).empty() ? nlohmann::json(nullptr) : nlohmann::json{{"file", mapPath(o)}};
  j["scoring"] = {{"file", scoringConfigPath(o)}, {"values", report::yamlFileJson(scoringConfigPath(o))}};
  j["run"] = {{"stack", stack},         {"plant", plant},        {"laps", o.laps},
              {"seed", o.seed},         {"noise", o.noise == "on"}, {"mpc_delay", o.mpc_delay}};
  return j;
}

}  // namespace codrive::app
