#pragma once
// Shared by `simulate` and `compare` (the command line's and the Python module's): options of a
// closed-loop run and running one.
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "loop/closed_loop.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

struct RunOptions {
  TrackVehicleOptions tv;
  int laps = 5;
  double ds_m = sim::kTroDs_m;
  std::uint64_t seed = 1;
  std::string noise = "on";
  std::string mpc_delay = "fixed";
  TroOptions tro;
  std::string mpc_file, llc_file;
  std::string stacks_file;   ///< --stacks-config ("": config/stacks.yaml)
  std::string map_file;      ///< --map: what the stack plans on ("": the --track file)
  std::string scoring_file;  ///< --scoring-config ("": config/scoring.yaml)
  bool progress = true;      ///< each run's progress on stderr (no option: on for the command line, off in Python)
};

/// One stack's run: what it raced with and what it did.
struct StackRun {
  sim::RaceSetup race;
  sim::RunSummary summary;
};

void addRunOptions(CLI::App* sub, RunOptions& o);
std::string mpcConfigPath(const RunOptions& o);
std::string llcConfigPath(const RunOptions& o);
std::string scoringConfigPath(const RunOptions& o);
std::string stacksConfigPath(const RunOptions& o);
/// The map --map means ("" without it; a bundled track's name like --track).
std::string mapPath(const RunOptions& o);
/// TRO and everything the runs need for the stack of that name (config/stacks.yaml, or an
/// ablation "<stack>-<aid>"); an unknown name is an InputError naming the file's stacks.
/// track: the --track file as announceTrack read it (read again when null).
sim::RaceSetup prepareRaceFrom(const RunOptions& o, const std::string& stack = "full",
                               std::shared_ptr<const track::TrackFile> track = nullptr);
/// Runs one stack on one plant and, given a DIR ("": nothing written), writes DIR/summary.json,
/// log.csv, mpc_steps.csv, and for the report raceline.csv (the line it tracked), track.csv and
/// cones.csv.
sim::RunSummary runAndWrite(const sim::RaceSetup& race, const RunOptions& o, sim::PlantKind plant,
                            const std::string& dir);
/// summary.json's content: the run and what it was made with (runSettingsJson).
nlohmann::json runSummaryJson(const sim::RaceSetup& race, const RunOptions& o, sim::PlantKind plant,
                              const sim::RunSummary& s);
/// DIR/report.html; a missing asset is a warning on stderr (the run's outputs stand).
void writeReportOf(const std::string& dir);
/// 0 when the run completed on track, 3 otherwise (with a line on stderr saying why).
int runStatus(const sim::RunSummary& s);

}  // namespace codrive::app
