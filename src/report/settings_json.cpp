#include "report/settings_json.hpp"

#include <cmath>

namespace codrive::report {

nlohmann::json vehicleParamsJson(const model::VehicleParams& p) {
  return core::settingsJson(model::vehicleParamsTable(), p);
}

nlohmann::json trackSettingsJson(const std::string& file, const track::ReferencePath& track,
                                 const track::TrackOptions& options) {
  return {{"file", file},
          {"name", track.name()},
          {"length_m", track.length()},
          {"margin_m", options.safety_margin_m},
          {"smoothing_m", options.smoothing},
          {"resample_spacing_m", options.resample_spacing_m}};
}

nlohmann::json finiteOrNull(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

nlohmann::json stackJson(const sim::StackSpec& s, double track_margin_m) {
  nlohmann::json j = core::settingsJson(sim::stackSettingsTable(), s);
  j["name"] = s.name;
  j["torque_vectoring"] = s.torque_vectoring;
  j["track_margin_m"] = track_margin_m;  // in effect: --track-margin overrides the stack's
  return j;
}

}  // namespace codrive::report
