#pragma once
// Everything a closed-loop run needs before the car moves: track, planning model, the TRO line
// (offline), the racing line as MPC-Curv's reference path, and the MPC tuning.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "planning/emergency_settings.hpp"
#include "planning/grip_observer.hpp"
#include "planning/mpc_file.hpp"
#include "planning/mpc_settings.hpp"
#include "planning/planning_grip.hpp"
#include "planning/raceline.hpp"
#include "loop/stack_spec.hpp"
#include "loop/world.hpp"
#include "track/map_errors.hpp"
#include "track/track_options.hpp"

namespace codrive::sim {

/// TRO's spatial step [m] unless told otherwise (--ds): the paper's.
inline constexpr double kTroDs_m = 0.5;

/// What a race is prepared from: the files as the caller read them (nothing here opens a file).
struct RaceInputs {
  /// The world: the true track and its cones (required).
  std::shared_ptr<const track::TrackFile> track;
  /// The map the stack plans on, e.g. a mapping run's (null: the track file itself).
  std::shared_ptr<const track::TrackFile> map;
  /// Errors of a mapping run put on the stack's map (a cone map), reproducible from map_seed.
  track::MapErrors map_errors;
  std::uint64_t map_seed = 1;
  model::VehicleParams vehicle;  ///< the planning model as the vehicle file gives it
  planning::MpcFile mpc;         ///< config/mpc.yaml
  planning::TroSettings tro;     ///< TRO tuning (config/tro.yaml), its solver as asked
  /// Room kept free at each edge [m]; NaN: the stack's own (StackSpec::track_margin_m).
  double track_margin_m = std::numeric_limits<double>::quiet_NaN();
  double vmax_mps = 1e9;
  double ds_m = kTroDs_m;
  /// The stack that races (config/stacks.yaml): whether its TRO has M_tv, the share of the
  /// model's grip it plans with, its margin. Required (a stack without a name is
  /// std::invalid_argument).
  StackSpec stack;
};

struct RaceSetup {
  StackSpec stack;                    ///< whose line and planning model these are
  std::string track_name;
  double track_margin_m = 0.0;
  track::TrackOptions track_options;  ///< how the track file became the track
  planning::TroSettings tro_settings; ///< the TRO's, as solved
  double planning_grip_1 = 1.0;        ///< the stack's share of the model's grip
  model::VehicleParams vehicle;        ///< the planning model, its lambda scaled by that share
  std::shared_ptr<const track::ReferencePath> track;      ///< the stack's map: centre line, widths less margin
  World world;                                            ///< where the car drives: the true track and cones
  planning::TroResult tro;
  planning::Raceline line;
  planning::MpcSettings mpc;
  planning::EmergencySettings emergency;  ///< the safety layer's (emergency: of the MPC file)
  planning::GripCorrectionSettings grip;  ///< the grip observer's tuning (grip_observer:), used by a
                                          ///< stack with that aid
};

/// Builds the tracks and solves TRO. Bad input -> InputError; a failed TRO -> SolverError.
RaceSetup prepareRace(const RaceInputs& in);

}  // namespace codrive::sim
