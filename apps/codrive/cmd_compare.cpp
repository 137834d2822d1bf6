// codrive compare: TRO, the paper's full stack and its baseline on one track (the paper's table),
// and codrive's full stack (the paper's with codrive's aids) reported apart.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "compare_run.hpp"

namespace codrive::app {

namespace {
int runCompare(const CompareOptions& o) {
  const Comparison c = compare(o);
  std::printf("\n%-32s %10s %10s\n", c.full.race.track_name.c_str(), "best [s]", "mean [s]");
  std::printf("%-32s %10.2f %10s\n", "TRO (upper bound)", c.full.race.tro.lap_time_s, "-");
  std::printf("%-32s %10.2f %10s\n", "TRO without M_tv", c.baseline.race.tro.lap_time_s, "-");
  auto row = [](const char* name, const sim::RunSummary& s) {
    if (s.laps.size() >= 2)
      std::printf("%-32s %10.2f %10.2f%s\n", name, s.best_lap_s, s.mean_lap_s, s.left_track ? "  (left the track)" : "");
    else
      std::printf("%-32s %10s %10s  (%s)\n", name, "-", "-", s.failure.empty() ? "no flying lap" : s.failure.c_str());
  };
  row("paper's full stack", c.paper.summary);
  row("baseline (no M_tv, basic LLC)", c.baseline.summary);
  std::printf("codrive's additions, apart:\n");
  row("full stack (paper + aids)", c.full.summary);
  // The baseline is the ablation being measured: its leaving the track is a result of the
  // comparison (reported above and in compare.json), not a failure of the command.
  const sim::RunSummary& base = c.baseline.summary;
  const sim::RunSummary& paper = c.paper.summary;
  if (!base.completed || base.left_track) std::cerr << "codrive: note: the baseline did not complete its laps on track\n";
  if (!paper.completed || paper.left_track)
    std::cerr << "codrive: note: the paper's stack did not complete its laps on track\n";
  return runStatus(c.full.summary);
}
}  // namespace

void addCompareCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("compare", "TRO, the paper's stack and its baseline on one track (the paper's lap-time table), and codrive's full stack");
  auto o = std::make_shared<CompareOptions>();
  addCompareOptions(sub, *o);
  sub->get_option("--out")->required();
  sub->callback([&action, o] { action = [o] { return runCompare(*o); }; });
}

}  // namespace codrive::app
