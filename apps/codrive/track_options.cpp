#include "track_options.hpp"

#include "command.hpp"

namespace codrive::app {

void addTrackVehicleOptions(CLI::App* sub, TrackVehicleOptions& o) {
  sub->add_option("--track", o.track_file, "track file: centre-line CSV, cone CSV or cone YAML (default: bundled)");
  sub->add_option("--vehicle", o.vehicle_file, "vehicle YAML (default: bundled)");
  sub->add_option("--vmax", o.vmax_mps, "speed limit [m/s]")->check(CLI::Range(0.5, 200.0));
  sub->add_option("--track-margin", o.track_margin_m, "margin kept free at each track edge [m]")
      ->check(CLI::Range(0.0, 5.0));
}

track::ReferencePath loadTrackFrom(const TrackVehicleOptions& o) {
  track::TrackOptions opt;
  opt.safety_margin_m = o.track_margin_m;
  return track::loadTrack(trackPath(o), opt);
}

std::string trackPath(const TrackVehicleOptions& o) { return o.track_file.empty() ? defaultTrackPath() : o.track_file; }

std::string vehiclePath(const TrackVehicleOptions& o) {
  return o.vehicle_file.empty() ? defaultVehiclePath() : o.vehicle_file;
}

model::VehicleParams loadVehicleFrom(const TrackVehicleOptions& o) { return model::loadVehicleParams(vehiclePath(o)); }

}  // namespace codrive::app
