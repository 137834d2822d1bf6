#pragma once
// What summary.json and tro.json record as `settings`: the files and the values in effect.
#include <string>

#include <nlohmann/json.hpp>

#include "planning/tro.hpp"
#include "race_run.hpp"

namespace codrive::app {

/// tro.json: the track (file, options), the vehicle (file, planning parameters) and the TRO's
/// settings (its file with the values read, requested ds, speed limit, torque vectoring, the
/// solver that was asked for, the share of the model's grip planned with); each settings file's
/// values as in effect, under the file's keys (its settings table).
nlohmann::json troSettingsJson(const std::string& track_file, const track::ReferencePath& track,
                               const track::TrackOptions& track_options, const std::string& vehicle_file,
                               const model::VehicleParams& vehicle, const std::string& tro_file,
                               const planning::TroSettings& tro, double ds_m, double planning_grip_1 = 1.0);

/// summary.json: troSettingsJson of the run's line, plus the MPC and LLC files with their values as
/// run, and the run's own options.
nlohmann::json runSettingsJson(const sim::RaceSetup& race, const RunConfig& c, const RunOptions& o,
                               sim::PlantKind plant);

}  // namespace codrive::app
