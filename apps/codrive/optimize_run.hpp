#pragma once
// `codrive optimize`: the offline trajectory optimisation (TRO) of a track, for the command line
// and the Python module alike.
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "planning/raceline.hpp"
#include "planning/tro_accuracy.hpp"
#include "loop/race_setup.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

struct OptimizeOptions {
  TrackVehicleOptions tv;
  double ds_m = sim::kTroDs_m;
  TroOptions tro;
  std::string out;  ///< "": nothing written
};

/// The track and vehicle options, --ds, the TRO's and --out (optional here; the command line
/// requires it).
void addOptimizeOptions(CLI::App* sub, OptimizeOptions& o);

struct Optimization {
  std::shared_ptr<const track::ReferencePath> track;
  planning::TroResult tro;
  /// The racing line, its accuracy and tro.json; none when the solver returned no solution.
  std::optional<planning::Raceline> line;
  std::optional<planning::TroAccuracy> accuracy;
  nlohmann::json tro_json;
};

/// Solves TRO on the track; given out, writes raceline.csv, raceline_tum.csv, tro.json and the
/// track files as the command does (also for a solve that did not converge, to inspect it).
/// Says on stderr what it solved and how it went. Bad input -> InputError.
Optimization optimize(const OptimizeOptions& o);

}  // namespace codrive::app
