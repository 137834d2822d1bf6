#pragma once
// Command-line options shared by the commands that read a track and a vehicle.
#include <CLI/CLI.hpp>

#include <limits>
#include <string>

#include "model/vehicle_params.hpp"
#include "track/reference_path.hpp"

namespace codrive::app {

struct TrackVehicleOptions {
  std::string track_file;
  std::string vehicle_file;
  double track_margin_m = 0.6;   ///< kept free at each edge: cone radius plus the stack's tracking error on the car
  double vmax_mps = std::numeric_limits<double>::infinity();
};

void addTrackVehicleOptions(CLI::App* sub, TrackVehicleOptions& o);
track::ReferencePath loadTrackFrom(const TrackVehicleOptions& o);
std::string trackPath(const TrackVehicleOptions& o);  ///< --track, else the bundled default
model::VehicleParams loadVehicleFrom(const TrackVehicleOptions& o);
std::string vehiclePath(const TrackVehicleOptions& o);

}  // namespace codrive::app
