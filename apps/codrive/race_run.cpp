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
      ->transform(CLI::CheckedTransformer(std::map<std::string, sim::MpcDelayMode>{
          {"fixed", sim::MpcDelayMode::kFixed}, {"measured", sim::MpcDelayMode::kMeasured}}))
      ->default_str("fixed");
  sub->add_option("--mpc-config", o.mpc_file, "MPC-Curv tuning (default: config/mpc.yaml)");
  sub->add_option("--llc-config", o.llc_file, "LLC tuning (default: config/llc.yaml)");
  sub->add_option("--stacks-config", o.stacks_file,
                  "the stacks: LLC, aids, grip share and margin of each (default: config/stacks.yaml)");
  sub->add_option("--map", o.map_file,
                  "the map the stack plans on, e.g. a mapping run's (default: the --track file, which stays "
                  "the world the car drives and is scored in)");
  sub->add_option("--scoring-config", o.scoring_file, "the penalties of a scored lap (default: config/scoring.yaml)");
}

RunConfig loadRunConfigFrom(const RunOptions& o) { return loadRunConfig(o, announceTrack(o.tv).file); }

sim::RaceSetup prepareRaceFrom(const RunConfig& c, const RunOptions& o, const std::string& stack) {
  sim::RaceInputs in = raceInputsOf(c, o.tv, stackOf(c, stack));
  in.ds_m = o.ds_m;
  const RunFileNames& f = c.files;
  std::cerr << "codrive: trajectory optimisation of " << (f.map.empty() ? f.track : f.map)
            << (f.map.empty() ? "" : " (the stack's map of " + f.track + ")") << "\n";
  sim::RaceSetup race = sim::prepareRace(in);
  std::cerr << "codrive: TRO lap " << race.tro.lap_time_s << " s (" << race.tro.iterations << " " << race.tro.solver
            << " iterations, "
            << race.tro.solve_time_s << " s)\n";
  return race;
}

void runAndWrite(StackRun& run, const RunConfig& c, const RunOptions& o, sim::PlantKind plant, const std::string& dir) {
  const sim::RaceSetup& race = run.race;
  const std::string& stack = race.stack.name;
  if (!dir.empty()) report::ensureDirectory(dir);
  sim::LoopOptions lo;
  lo.laps = o.laps;
  lo.noise = o.noise == "on";
  lo.seed = o.seed;
  lo.mpc_delay = o.mpc_delay;
  lo.scoring = c.scoring;
  if (o.progress) lo.progress = progressPrinter(stack + "/" + sim::toString(plant));
  sim::RunSummary& s = run.summary;
  s = plant == sim::PlantKind::kModel ? sim::runOnModel(race, lo) : sim::runOnCar(race, carInputsOf(c), lo);
  if (o.progress) progressDone();
  run.settings = runSettingsJson(race, c, o, plant);
  if (dir.empty()) return;
  report::writeSummaryJson(s, dir + "/summary.json", run.settings);
  report::writeLogCsv(s, dir + "/log.csv");
  report::writeMpcStepsCsv(s, dir + "/mpc_steps.csv");
  // what the report draws the run against: the line it tracked and the track's real edges
  report::writeRacelineCsv(race.line, dir + "/raceline.csv");
  report::writeTrackFiles(*race.track, race.world.map, dir);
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
