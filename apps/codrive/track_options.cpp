#include "track_options.hpp"

#include <cmath>
#include <iostream>

#include "bundled_tracks.hpp"
#include "data_paths.hpp"
#include "track/track_file_info.hpp"

namespace codrive::app {

void addTrackVehicleOptions(CLI::App* sub, TrackVehicleOptions& o, bool stack_margin) {
  sub->add_option("--track", o.track_file,
                  "track: a file (centre-line CSV, cone CSV or cone YAML) or the name of a bundled track "
                  "(codrive tracks lists them) (default: data/tracks/default_circuit.csv)");
  sub->add_option("--vehicle", o.vehicle_file, "vehicle YAML (default: config/vehicle.yaml)");
  sub->add_option("--vmax", o.vmax_mps, "speed limit [m/s] (default: none)")->check(CLI::Range(0.5, 200.0));
  if (stack_margin) {
    sub->add_option("--track-margin", o.track_margin_m,
                    "room kept free at each track edge [m], for every stack (default: each stack's own, "
                    "config/stacks.yaml)")
        ->check(CLI::Range(0.0, 5.0));
  } else {
    o.track_margin_m = track::kStackTrackMargin_m;
    sub->add_option("--track-margin", o.track_margin_m, "room kept free at each track edge [m]")
        ->check(CLI::Range(0.0, 5.0))
        ->capture_default_str();
  }
}

std::string trackPath(const TrackVehicleOptions& o) { return resolveTrackArgument(o.track_file); }

AnnouncedTrack announceTrack(const TrackVehicleOptions& o) {
  const std::string path = trackPath(o);
  track::TrackFile file = track::readTrackFile(path);
  const std::string note = track::skippedConesNote(track::inspectTrackFile(file));
  if (!note.empty()) std::cerr << "codrive: note: " << note << "\n";
  // What the builder changes of the track at the commands' margin (a width clipped in a hairpin).
  track::ReferencePath built = track::buildTrack(file, trackOptionsFrom(o));
  for (const std::string& n : built.notes())
    std::cerr << "codrive: note: " << path << ": " << n << "\n";
  return {std::move(file), std::move(built)};
}

track::TrackOptions trackOptionsFrom(const TrackVehicleOptions& o) {
  track::TrackOptions opt;
  opt.safety_margin_m = std::isnan(o.track_margin_m) ? track::kStackTrackMargin_m : o.track_margin_m;
  return opt;
}

std::string vehiclePath(const TrackVehicleOptions& o) {
  return o.vehicle_file.empty() ? defaultVehiclePath() : o.vehicle_file;
}

model::VehicleParams loadVehicleFrom(const TrackVehicleOptions& o) { return model::loadVehicleParams(vehiclePath(o)); }

}  // namespace codrive::app
