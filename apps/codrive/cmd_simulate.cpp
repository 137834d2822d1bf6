// codrive simulate: one stack driving laps in closed loop (four-wheel car or planning model).
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "race_run.hpp"

namespace codrive::app {

namespace {
struct SimulateOptions {
  RunOptions run;
  std::string stack = "full";
  std::string plant = "car";
  std::string out;
};

int runSimulate(const SimulateOptions& o) {
  announceTrack(o.run.tv);
  const sim::RaceSetup race = prepareRaceFrom(o.run, o.stack);
  const sim::RunSummary s = runAndWrite(race, o.run, o.plant, o.out);
  std::printf("%s stack on the %s, %s: best flying lap %.3f s, mean %.3f s (TRO %.3f s), left track: %s\n",
              o.stack.c_str(), o.plant == "car" ? "four-wheel car" : "planning model", race.track_name.c_str(),
              s.best_lap_s, s.mean_lap_s, s.tro_lap_time_s, s.left_track ? "yes" : "no");
  std::printf("MPC step: median %.2f ms, p99 %.2f ms, max %.2f ms, %d failures; %.1fx real time\n", s.mpc.median_ms,
              s.mpc.p99_ms, s.mpc.max_ms, s.mpc_failures, s.realtime_factor);
  writeReportOf(o.out);
  return runStatus(s);
}
}  // namespace

void addSimulateCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("simulate", "drive laps in closed loop and write summary.json, log.csv and report.html");
  auto o = std::make_shared<SimulateOptions>();
  addRunOptions(sub, o->run);
  sub->add_option("--stack", o->stack,
                  "a stack of --stacks-config: baseline (the paper's baseline), paper (the paper's full stack), "
                  "full (paper with codrive's aids), baseline+aids; or <stack>-<aid> (that stack without one aid)")
      ->capture_default_str();
  sub->add_option("--plant", o->plant, "car (four-wheel simulator) or model (the planning model itself)")
      ->check(CLI::IsMember({"car", "model"}))
      ->capture_default_str();
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runSimulate(*o); }; });
}

}  // namespace codrive::app
