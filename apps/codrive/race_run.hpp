#pragma once
// Shared by `simulate` and `compare` (the command line's and the Python module's): options of a
// closed-loop run and running one.
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "loop/closed_loop.hpp"
#include "run_config.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

struct RunOptions : RunFileOptions {
  int laps = 5;
  double ds_m = sim::kTroDs_m;
  std::uint64_t seed = 1;
  std::string noise = "on";
  sim::MpcDelayMode mpc_delay = sim::MpcDelayMode::kFixed;
  bool progress = true;      ///< each run's progress on stderr (no option: on for the command line, off in Python)
};

/// One stack's run: what it raced with and what it did.
struct StackRun {
  sim::RaceSetup race;
  sim::RunSummary summary;
  nlohmann::json settings;  ///< summary.json's `settings`: what the run was made with
};

void addRunOptions(CLI::App* sub, RunOptions& o);
/// The --track file announced (announceTrack) and every other file of the options, read once.
RunConfig loadRunConfigFrom(const RunOptions& o);
/// TRO and everything the runs need for the stack of that name (config/stacks.yaml, or an
/// ablation "<stack>-<aid>"); an unknown name is an InputError naming the file's stacks.
sim::RaceSetup prepareRaceFrom(const RunConfig& c, const RunOptions& o, const std::string& stack = "full");
/// Runs run.race on one plant (its summary and settings filled in) and, given a DIR ("":
/// nothing written), writes DIR/summary.json, log.csv, mpc_steps.csv, and for the report
/// raceline.csv (the line it tracked), track.csv and cones.csv.
void runAndWrite(StackRun& run, const RunConfig& c, const RunOptions& o, sim::PlantKind plant, const std::string& dir);
/// DIR/report.html; a missing asset is a warning on stderr (the run's outputs stand).
void writeReportOf(const std::string& dir);
/// 0 when the run completed on track, 3 otherwise (with a line on stderr saying why).
int runStatus(const sim::RunSummary& s);

}  // namespace codrive::app
