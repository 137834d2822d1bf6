#pragma once
// The settings a run was made with, as JSON for summary.json and tro.json: the vehicle's planning
// parameters, how the track file became the track, and a tuning file's values as written.
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "model/vehicle_params.hpp"
#include "loop/stack_spec.hpp"
#include "track/reference_path.hpp"

namespace codrive::report {

/// The planning model's parameters, nested as the vehicle file's sections
/// ({"chassis": {"mass_kg": ...}, "tyre": {"front": {...}}, ...}).
nlohmann::json vehicleParamsJson(const model::VehicleParams& p);

/// The track in effect: its file, name, length and the options it was built with.
nlohmann::json trackSettingsJson(const std::string& file, const track::ReferencePath& track,
                                 const track::TrackOptions& options);

/// A YAML tuning file's values (maps, lists, numbers, booleans, text) as JSON, so a result keeps
/// what the file said when it was run, whatever changes the file later sees.
nlohmann::json yamlNodeJson(const YAML::Node& doc);

/// A stack as raced: its name, LLC, torque vectoring, aids, grip share and the margin in effect.
nlohmann::json stackJson(const sim::StackSpec& stack, double track_margin_m);

/// A number, or null where it is not finite (no speed limit: infinity).
nlohmann::json finiteOrNull(double value);

}  // namespace codrive::report
