#pragma once
// The shipped race on a track: the bundled vehicle, MPC, TRO, LLC and stacks files, read as
// `codrive simulate` reads them. Tests change what they study (the vehicle, the MPC settings) on
// the inputs, or take the prepared race without wall-clock cut-offs.
#include <memory>
#include <string>

#include "control/llc_config.hpp"
#include "loop/closed_loop.hpp"
#include "loop/race_setup.hpp"
#include "loop/stack_spec.hpp"
#include "planning/mpc_file.hpp"
#include "planning/tro_settings.hpp"
#include "sim/car/car_params.hpp"
#include "support/bundled_vehicle.hpp"
#include "track/reference_path.hpp"

namespace codrive::testing {

/// A track file as read (RaceInputs::track, RaceInputs::map).
inline std::shared_ptr<const track::TrackFile> readTrack(const std::string& path) {
  return std::make_shared<const track::TrackFile>(track::readTrackFile(path));
}

/// `stack` on a track file with the bundled MPC, TRO and stacks files, planning with the
/// vehicle file's model (the bundled car unless told otherwise).
inline sim::RaceInputs raceInputsFor(const std::string& track_file, const std::string& stack = "full",
                                     const std::string& vehicle_file = bundledFile("config/vehicle.yaml")) {
  sim::RaceInputs in;
  in.track = readTrack(track_file);
  in.vehicle = model::loadVehicleParams(vehicle_file);
  in.mpc = planning::loadMpcFile(bundledFile("config/mpc.yaml"));
  in.tro = planning::loadTroSettings(bundledFile("config/tro.yaml"));
  in.stack = sim::loadStack(bundledFile("config/stacks.yaml"), stack);
  return in;
}

inline sim::RaceInputs bundledRaceInputs(const std::string& stack = "full",
                                         const std::string& track_file = bundledFile("data/tracks/default_circuit.csv")) {
  return raceInputsFor(track_file, stack);
}

/// The car side of a run: `plant` (a perturbed car) with the bundled LLC tuning.
inline sim::CarInputs carInputsWith(const sim::CarParams& plant) {
  return {plant, control::loadLlcConfig(bundledFile("config/llc.yaml"))};
}

/// The car side of a run: the vehicle file's sim: section with the bundled LLC tuning.
inline sim::CarInputs carInputsFor(const std::string& vehicle_file = bundledFile("config/vehicle.yaml")) {
  return carInputsWith(sim::loadCarParams(vehicle_file));
}

/// The race prepared from `in` with no wall-clock cut-off on MPC-Curv: a test's outcome must not
/// depend on the machine's load (the real-time behaviour is measured by bench_mpc).
inline sim::RaceSetup preparedWithoutDeadline(const sim::RaceInputs& in) {
  sim::RaceSetup race = sim::prepareRace(in);
  race.mpc.sqp.time_limit_s = 1.0;
  return race;
}

}  // namespace codrive::testing
