#include "race_run.hpp"

#include <iostream>

#include "bundled_tracks.hpp"
#include "data_paths.hpp"
#include "core/error.hpp"
#include "progress.hpp"
#include "report/html_report.hpp"
#include "report/output_file.hpp"
#include "report/raceline_writer.hpp"
#include "report/summary_writer.hpp"
#include "run_settings.hpp"
#include "report/track_writer.hpp"

namespace codrive::app {

void addRunOptions(CLI::App* sub, RunOptions& o) {
  addTrackVehicleOptions(sub, o.tv);
  sub->add_option("--laps", o.laps, "laps to drive (lap 1 from standstill)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--ds", o.ds_m, "TRO's spatial discretisation [m]")
      ->check(CLI::Range(0.05, 10.0))
      ->capture_default_str();
  addTroOptions(sub, o.tro);
  sub->add_option("--seed", o.seed, "seed of the sensor noise")->capture_default_str();
  sub->add_option("--noise", o.noise, "sensor noise on|off")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_option("--mpc-delay", o.mpc_delay,
                  "MPC -> LLC latency: fixed (sim.delays.mpc_computation_s, reproducible) or measured "
                  "(each solve's time)")
      ->check(CLI::IsMember({"fixed", "measured"}))
      ->capture_default_str();
  sub->add_option("--mpc-config", o.mpc_file, "MPC-Curv tuning (default: config/mpc.yaml)");
  sub->add_option("--llc-config", o.llc_file, "LLC tuning (default: config/llc.yaml)");
  sub->add_option("--stacks-config", o.stacks_file,
                  "the stacks: LLC, aids, grip share and margin of each (default: config/stacks.yaml)");
  sub->add_option("--map", o.map_file,
                  "the map the stack plans on, e.g. a mapping run's (default: the --track file, which stays "
                  "the world the car drives and is scored in)");
  sub->add_option("--scoring-config", o.scoring_file, "the penalties of a scored lap (default: config/scoring.yaml)");
}

std::string mpcConfigPath(const RunOptions& o) { return o.mpc_file.empty() ? dataPath("config/mpc.yaml") : o.mpc_file; }
std::string llcConfigPath(const RunOptions& o) { return o.llc_file.empty() ? dataPath("config/llc.yaml") : o.llc_file; }
std::string scoringConfigPath(const RunOptions& o) {
  return o.scoring_file.empty() ? dataPath("config/scoring.yaml") : o.scoring_file;
}
std::string stacksConfigPath(const RunOptions& o) {
  return o.stacks_file.empty() ? dataPath("config/stacks.yaml") : o.stacks_file;
}
std::string mapPath(const RunOptions& o) { return o.map_file.empty() ? "" : resolveTrackArgument(o.map_file); }

sim::RaceSetup prepareRaceFrom(const RunOptions& o, const std::string& stack,
                               std::shared_ptr<const track::TrackFile> track) {
  sim::RaceInputs in;
  in.track_file = trackPath(o.tv);
  in.track_data = std::move(track);
  in.map_file = mapPath(o);
  in.vehicle_file = vehiclePath(o.tv);
  in.mpc_file = mpcConfigPath(o);
  in.track_margin_m = o.tv.track_margin_m;
  in.ds_m = o.ds_m;
  in.vmax_mps = o.tv.vmax_mps;
  in.stack = sim::loadStack(stacksConfigPath(o), stack);
  in.tro_file = troConfigPath(o.tro);
  in.tro_solver = o.tro.solver;
  std::cerr << "codrive: trajectory optimisation of " << (in.map_file.empty() ? in.track_file : in.map_file)
            << (in.map_file.empty() ? "" : " (the stack's map of " + in.track_file + ")") << "\n";
  sim::RaceSetup race = sim::prepareRace(in);
  std::cerr << "codrive: TRO lap " << race.tro.lap_time_s << " s (" << race.tro.iterations << " " << race.tro.solver
            << " iterations, "
            << race.tro.solve_time_s << " s)\n";
  return race;
}

sim::RunSummary runAndWrite(const sim::RaceSetup& race, const RunOptions& o, sim::PlantKind plant,
                            const std::string& dir) {
  const std::string& stack = race.stack.name;
  if (!dir.empty()) report::ensureDirectory(dir);
  sim::LoopOptions lo;
  lo.laps = o.laps;
  lo.noise = o.noise == "on";
  lo.seed = o.seed;
  lo.mpc_delay = o.mpc_delay;
  lo.scoring = sim::loadScoringSettings(scoringConfigPath(o));
  if (o.progress) lo.progress = progressPrinter(stack + "/" + sim::toString(plant));
  sim::RunSummary s;
  if (plant == sim::PlantKind::kModel) {
    s = sim::runOnModel(race, lo);
  } else {
    sim::CarLoopFiles files{vehiclePath(o.tv), llcConfigPath(o)};
    s = sim::runOnCar(race, files, lo);
  }
  if (o.progress) progressDone();
  if (dir.empty()) return s;
  report::writeSummaryJson(s, dir + "/summary.json", runSettingsJson(race, o, plant));
  report::writeLogCsv(s, dir + "/log.csv");
  report::writeMpcStepsCsv(s, dir + "/mpc_steps.csv");
  // what the report draws the run against: the line it tracked and the track's real edges
  report::writeRacelineCsv(race.line, dir + "/raceline.csv");
  report::writeTrackFiles(*race.track, race.world.map, dir);
  return s;
}

nlohmann::json runSummaryJson(const sim::RaceSetup& race, const RunOptions& o, sim::PlantKind plant,
                              const sim::RunSummary& s) {
  return report::summaryJson(s, runSettingsJson(race, o, plant));
}

void writeReportOf(const std::string& dir) {
  try {
    std::cerr << "codrive: report " << report::writeReport(dir, reportAssets()) << "\n";
  } catch (const InputError& e) {
    // the run's outputs stand without their page; `codrive report DIR` can draw it later
    std::cerr << "codrive: warning: report not written: " << e.what() << "\n";
  }
}

int runStatus(const sim::RunSummary& s) {
  if (!s.completed) {
    std::cerr << "codrive: error: run stopped: " << s.failure << "\n";
    return 3;
  }
  if (s.left_track) {
    std::cerr << "codrive: error: the car left the track (by " << s.max_abs_n_excess_m << " m)\n";
    return 3;
  }
  return 0;
}

}  // namespace codrive::app
