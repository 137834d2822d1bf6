#pragma once
// The settings a run was made with, as JSON for summary.json and tro.json: the vehicle's planning
// parameters, how the track file became the track, and the stack as raced.
#include <string>

#include <nlohmann/json.hpp>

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


/// A stack as raced: its name, LLC, torque vectoring, aids, grip share and the margin in effect.
nlohmann::json stackJson(const sim::StackSpec& stack, double track_margin_m);

/// A number, or null where it is not finite (no speed limit: infinity).
nlohmann::json finiteOrNull(double value);

}  // namespace codrive::report
