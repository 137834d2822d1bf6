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
              {"values", core::settingsJson(planning::troSettingsTable(), tro)},
              {"ds_m", ds_m},
              {"vmax_mps", report::finiteOrNull(tro.vmax_mps)},
              {"vx_min_mps", tro.vx_min_mps},
              {"torque_vectoring", tro.torque_vectoring},
              {"planning_grip_1", planning_grip_1},
              {"solver", tro.solver}};
  return j;
}

nlohmann::json runSettingsJson(const sim::RaceSetup& race, const RunConfig& c, const RunOptions& o,
                               sim::PlantKind plant) {
  const std::string& stack = race.stack.name;
  const RunFileNames& f = c.files;
  nlohmann::json j = troSettingsJson(f.track, *race.track, race.track_options, f.vehicle, race.vehicle, f.tro,
                                     race.tro_settings, o.ds_m, race.planning_grip_1);
  // the MPC file's three tables: MPC-Curv's, the safety layer's, the grip observers'
  nlohmann::json mpc_values = core::settingsJson(planning::mpcSettingsTable(), race.mpc);
  mpc_values.update(core::settingsJson(planning::emergencySettingsTable(), race.emergency));
  mpc_values.update(core::settingsJson(planning::gripObserverSettingsTable(), race.grip));
  j["mpc"] = {{"file", f.mpc},
              {"values", mpc_values},
              {"vmax_mps", report::finiteOrNull(o.tv.vmax_mps)},
              {"torque_vectoring", race.stack.torque_vectoring}};
  if (plant == sim::PlantKind::kCar) {
    j["llc"] = {{"file", f.llc},
                {"values", core::settingsJson(control::llcConfigTable(), c.llc)},
                {"section", race.stack.baseline_llc ? "baseline" : "full"}};
  }
  j["stack"] = report::stackJson(race.stack, race.track_margin_m);
  j["stack"]["file"] = f.stacks;
  j["map"] = f.map.empty() ? nlohmann::json(nullptr) : nlohmann::json{{"file", f.map}};
  j["scoring"] = {{"file", f.scoring}, {"values", core::settingsJson(sim::scoringSettingsTable(), c.scoring)}};
  j["run"] = {{"stack", stack},         {"plant", plant},        {"laps", o.laps},
              {"seed", o.seed},         {"noise", o.noise == "on"}, {"mpc_delay", sim::toString(o.mpc_delay)}};
  return j;
}

}  // namespace codrive::app
