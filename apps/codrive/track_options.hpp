#pragma once
// Command-line options shared by the commands that read a track and a vehicle.
#include <CLI/CLI.hpp>

#include <limits>
#include <string>

#include "model/vehicle_params.hpp"
#include "track/reference_path.hpp"

namespace codrive::app {

struct TrackVehicleOptions {
  std::string track_file;  ///< as given: a path or a bundled track's name ("" = the default track)
  std::string vehicle_file;
  /// --track-margin; NaN: the stack's own (config/stacks.yaml), optimize's kStackTrackMargin_m
  double track_margin_m = std::numeric_limits<double>::quiet_NaN();
  double vmax_mps = std::numeric_limits<double>::infinity();
};

/// stack_margin: the commands that race stacks, each with its own margin unless --track-margin
/// is given; optimize (false) keeps kStackTrackMargin_m.
void addTrackVehicleOptions(CLI::App* sub, TrackVehicleOptions& o, bool stack_margin = true);
/// The track file --track means (see resolveTrackArgument).
std::string trackPath(const TrackVehicleOptions& o);
/// Checks the track file and says once on stderr which of its cones mark no boundary (one
/// line) and what building the track at the options' margin changes of it (one line each,
/// ReferencePath::notes); the commands call it first. Returns trackPath(o).
/// The --track file as read and the track it makes at the commands' margin; their notes are said
/// on stderr.
struct AnnouncedTrack {
  track::TrackFile file;
  track::ReferencePath track;
};
AnnouncedTrack announceTrack(const TrackVehicleOptions& o);
track::TrackOptions trackOptionsFrom(const TrackVehicleOptions& o);
model::VehicleParams loadVehicleFrom(const TrackVehicleOptions& o);
std::string vehiclePath(const TrackVehicleOptions& o);

}  // namespace codrive::app
