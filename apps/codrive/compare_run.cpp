#include "compare_run.hpp"

#include <algorithm>

#include "report/output_file.hpp"
#include "report/raceline_writer.hpp"
#include "report/track_writer.hpp"
#include "run_settings.hpp"

namespace codrive::app {

void addCompareOptions(CLI::App* sub, CompareOptions& o) {
  addRunOptions(sub, o.run);
  sub->add_option("--out", o.out, "output directory (created if missing)");
}

namespace {

std::string under(const std::string& out, const std::string& dir) { return out.empty() ? "" : out + "/" + dir; }

nlohmann::json entry(const sim::RunSummary& s) {
  return nlohmann::json{{"best_lap_s", s.best_lap_s}, {"mean_lap_s", s.mean_lap_s}, {"left_track", s.left_track},
                        {"completed", s.completed}, {"flying_laps", std::max(0, static_cast<int>(s.laps.size()) - 1)}};
}

}  // namespace

Comparison compare(const CompareOptions& o) {
  const RunConfig config = loadRunConfigFrom(o.run);
  if (!o.out.empty()) report::ensureDirectory(o.out);
  Comparison c;
  c.full.race = prepareRaceFrom(config, o.run, "full");
  const sim::RaceSetup& race = c.full.race;
  c.tro = report::troJson(race.tro, race.line,
                          troSettingsJson(config.files.track, *race.track, race.track_options, config.files.vehicle,
                                          race.vehicle, config.files.tro, race.tro_settings,
                                          o.run.ds_m, race.planning_grip_1));
  if (!o.out.empty()) {
    report::ensureDirectory(o.out + "/tro");
    report::writeRacelineCsv(race.line, o.out + "/tro/raceline.csv");
    report::writeRacelineTum(race.line, o.out + "/tro/raceline_tum.csv");
    report::openOutput(o.out + "/tro/tro.json") << c.tro.dump(2) << '\n';
    report::writeTrackFiles(*race.track, race.world.map, o.out + "/tro");
  }
  runAndWrite(c.full, config, o.run, sim::PlantKind::kCar, under(o.out, "full"));
  // the paper's stack plans as the full one unless its tuning says otherwise: one TRO then
  c.paper.race = race;
  c.paper.race.stack = stackOf(config, "paper");
  if (!sim::plansAlike(c.paper.race.stack, race.stack)) c.paper.race = prepareRaceFrom(config, o.run, "paper");
  runAndWrite(c.paper, config, o.run, sim::PlantKind::kCar, under(o.out, "paper"));
  // the baseline cannot optimise torque vectoring: its line comes from TRO without M_tv
  c.baseline.race = prepareRaceFrom(config, o.run, "baseline");
  runAndWrite(c.baseline, config, o.run, sim::PlantKind::kCar, under(o.out, "baseline"));

  nlohmann::json& j = c.table;
  j["track"] = race.track_name;
  j["tro_lap_time_s"] = race.tro.lap_time_s;
  j["tro_without_torque_vectoring_lap_time_s"] = c.baseline.race.tro.lap_time_s;
  j["full"] = entry(c.full.summary);
  j["paper"] = entry(c.paper.summary);
  j["baseline"] = entry(c.baseline.summary);
  j["paper_tro_lap_time_s"] = c.paper.race.tro.lap_time_s;
  if (!o.out.empty()) {
    report::openOutput(o.out + "/compare.json") << j.dump(2) << '\n';
    writeReportOf(o.out);
  }
  return c;
}

}  // namespace codrive::app
