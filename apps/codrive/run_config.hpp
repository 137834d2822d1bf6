#pragma once
// Every file a closed-loop run reads, each read once, here at the edge: the library below works
// from the values and opens no file. simulate, compare and study load one RunConfig and prepare
// every stack's race from it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/llc_config.hpp"
#include "loop/closed_loop.hpp"
#include "loop/scoring.hpp"
#include "loop/stack_spec.hpp"
#include "planning/mpc_file.hpp"
#include "planning/tro_settings.hpp"
#include "sim/car/car_params.hpp"
#include "track/reference_path.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

/// The files as the run names them: summary.json's settings and the messages.
struct RunFileNames {
  std::string track, map, vehicle, mpc, llc, tro, stacks, scoring;  ///< map: "" without --map
};

/// Where a run's files are: each option's file or the bundled default.
struct RunFileOptions {
  TrackVehicleOptions tv;
  TroOptions tro;
  std::string mpc_file, llc_file, stacks_file, map_file, scoring_file;  ///< "": the bundled file
};

struct RunConfig {
  RunFileNames files;
  std::shared_ptr<const track::TrackFile> track;  ///< the world: the true track and its cones
  std::shared_ptr<const track::TrackFile> map;    ///< the stacks' map (null: the track file)
  model::VehicleParams vehicle;                   ///< the planning model (the vehicle file)
  /// The vehicle file's sim: section (plant side only); a file without one drives only --plant model.
  std::optional<sim::CarParams> plant;
  planning::MpcFile mpc;
  planning::TroSettings tro;                      ///< its solver as --solver asks
  control::LlcConfig llc;
  std::vector<sim::StackSpec> stacks;             ///< the stacks file's, in its order
  sim::ScoringSettings scoring;
};

/// Reads every file of the options once; `track` is the --track file as announceTrack read it.
/// Bad input -> InputError naming the file, line and key.
RunConfig loadRunConfig(const RunFileOptions& o, track::TrackFile track);

/// The stack `name` of the configuration's stacks file, or an ablation "<stack>-<aid>".
sim::StackSpec stackOf(const RunConfig& c, const std::string& name);

/// What sim::prepareRace needs for `stack`; the track margin and speed limit of the options.
sim::RaceInputs raceInputsOf(const RunConfig& c, const TrackVehicleOptions& tv, const sim::StackSpec& stack);

/// The car side of a run on the four-wheel simulator (a vehicle file without sim: -> InputError).
sim::CarInputs carInputsOf(const RunConfig& c);

}  // namespace codrive::app
