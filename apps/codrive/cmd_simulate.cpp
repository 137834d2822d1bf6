// codrive simulate: one stack driving laps in closed loop (four-wheel car or planning model).
#include <cstdio>

#include "command.hpp"
#include "simulate_run.hpp"

namespace codrive::app {

namespace {
int runSimulate(const SimulateOptions& o) {
  const StackRun r = simulate(o);
  const sim::RunSummary& s = r.summary;
  std::printf("%s stack on the %s, %s: best flying lap %.3f s, mean %.3f s (TRO %.3f s), left track: %s\n",
              o.stack.c_str(), o.plant == sim::PlantKind::kCar ? "four-wheel car" : "planning model", r.race.track_name.c_str(),
              s.best_lap_s, s.mean_lap_s, s.tro_lap_time_s, s.left_track ? "yes" : "no");
  std::printf("MPC step: median %.2f ms, p99 %.2f ms, max %.2f ms, %d failures; %.1fx real time\n", s.mpc.median_ms,
              s.mpc.p99_ms, s.mpc.max_ms, s.mpc_failures, s.realtime_factor);
  return runStatus(s);
}
}  // namespace

void addSimulateCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("simulate", "drive laps in closed loop and write summary.json, log.csv and report.html");
  auto o = std::make_shared<SimulateOptions>();
  addSimulateOptions(sub, *o);
  sub->get_option("--out")->required();
  sub->callback([&action, o] { action = [o] { return runSimulate(*o); }; });
}

}  // namespace codrive::app
