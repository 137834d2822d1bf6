// codrive compare: TRO, the paper's full stack and its baseline on one track (the paper's table),
// and codrive's full stack (the paper's with codrive's aids) reported apart.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "race_run.hpp"
#include "report/output_file.hpp"
#include "report/raceline_writer.hpp"
#include "run_settings.hpp"
#include "report/track_writer.hpp"

namespace codrive::app {

namespace {
struct CompareOptions {
  RunOptions run;
  std::string out;
};

int runCompare(const CompareOptions& o) {
  announceTrack(o.run.tv);
  report::ensureDirectory(o.out);
  const sim::RaceSetup race = prepareRaceFrom(o.run);
  report::ensureDirectory(o.out + "/tro");
  report::writeRacelineCsv(race.line, o.out + "/tro/raceline.csv");
  report::writeRacelineTum(race.line, o.out + "/tro/raceline_tum.csv");
  report::writeTroJson(race.tro, race.line, o.out + "/tro/tro.json",
                       troSettingsJson(trackPath(o.run.tv), *race.track, race.track_options, vehiclePath(o.run.tv),
                                       race.vehicle, troConfigPath(o.run.tro), race.tro_settings, o.run.ds_m,
                                       race.planning_grip_1));
  report::writeTrackFiles(*race.track, race.track_margin_m, trackPath(o.run.tv), o.out + "/tro");
  const sim::RunSummary full = runAndWrite(race, o.run, "car", o.out + "/full");
  // the paper's stack plans as the full one unless its tuning says otherwise: one TRO then
  sim::RaceSetup race_paper = race;
  race_paper.stack = sim::loadStack(stacksConfigPath(o.run), "paper");
  if (!sim::plansAlike(race_paper.stack, race.stack)) race_paper = prepareRaceFrom(o.run, "paper");
  const sim::RunSummary paper = runAndWrite(race_paper, o.run, "car", o.out + "/paper");
  // the baseline cannot optimise torque vectoring: its line comes from TRO without M_tv
  const sim::RaceSetup race_base = prepareRaceFrom(o.run, "baseline");
  const sim::RunSummary base = runAndWrite(race_base, o.run, "car", o.out + "/baseline");

  nlohmann::json j;
  j["track"] = race.track_name;
  j["tro_lap_time_s"] = race.tro.lap_time_s;
  j["tro_without_torque_vectoring_lap_time_s"] = race_base.tro.lap_time_s;
  auto entry = [](const sim::RunSummary& s) {
    return nlohmann::json{{"best_lap_s", s.best_lap_s}, {"mean_lap_s", s.mean_lap_s}, {"left_track", s.left_track},
                          {"completed", s.completed}, {"flying_laps", std::max(0, static_cast<int>(s.laps.size()) - 1)}};
  };
  j["full"] = entry(full);
  j["paper"] = entry(paper);
  j["baseline"] = entry(base);
  j["paper_tro_lap_time_s"] = race_paper.tro.lap_time_s;
  report::openOutput(o.out + "/compare.json") << j.dump(2) << '\n';

  std::printf("\n%-32s %10s %10s\n", race.track_name.c_str(), "best [s]", "mean [s]");
  std::printf("%-32s %10.2f %10s\n", "TRO (upper bound)", race.tro.lap_time_s, "-");
  std::printf("%-32s %10.2f %10s\n", "TRO without M_tv", race_base.tro.lap_time_s, "-");
  auto row = [](const char* name, const sim::RunSummary& s) {
    if (s.laps.size() >= 2)
      std::printf("%-32s %10.2f %10.2f%s\n", name, s.best_lap_s, s.mean_lap_s, s.left_track ? "  (left the track)" : "");
    else
      std::printf("%-32s %10s %10s  (%s)\n", name, "-", "-", s.failure.empty() ? "no flying lap" : s.failure.c_str());
  };
  row("paper's full stack", paper);
  row("baseline (no M_tv, basic LLC)", base);
  std::printf("codrive's additions, apart:\n");
  row("full stack (paper + aids)", full);
  // The baseline is the ablation being measured: its leaving the track is a result of the
  // comparison (reported above and in compare.json), not a failure of the command.
  writeReportOf(o.out);
  if (!base.completed || base.left_track) std::cerr << "codrive: note: the baseline did not complete its laps on track\n";
  if (!paper.completed || paper.left_track)
    std::cerr << "codrive: note: the paper's stack did not complete its laps on track\n";
  return runStatus(full);
}
}  // namespace

void addCompareCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("compare", "TRO, the paper's stack and its baseline on one track (the paper's lap-time table), and codrive's full stack");
  auto o = std::make_shared<CompareOptions>();
  addRunOptions(sub, o->run);
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runCompare(*o); }; });
}

}  // namespace codrive::app
