// codrive optimize: the offline trajectory optimisation (TRO) of a track.
#include <iostream>

#include "command.hpp"
#include "core/error.hpp"
#include "planning/raceline.hpp"
#include "planning/tro_accuracy.hpp"
#include "planning/raceline_clearance.hpp"
#include "report/map_json.hpp"
#include "report/output_file.hpp"
#include "report/raceline_writer.hpp"
#include "run_settings.hpp"
#include "sim/closed_loop/race_setup.hpp"
#include "report/track_writer.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

namespace {
struct OptimizeOptions {
  TrackVehicleOptions tv;
  double ds_m = sim::kTroDs_m;
  TroOptions tro;
  std::string out;
};

int runOptimize(const OptimizeOptions& o) {
  announceTrack(o.tv);
  const model::VehicleParams vehicle = loadVehicleFrom(o.tv);
  const track::TrackOptions track_options = trackOptionsFrom(o.tv);
  std::optional<track::ConeMap> cones;  // for the line's clearance to them
  const track::ReferencePath track = track::loadTrack(trackPath(o.tv), track_options, &cones);
  if (o.ds_m * 8.0 > track.length()) throw InputError("", 0, "--ds is too large for a track of " + std::to_string(track.length()) + " m");
  report::ensureDirectory(o.out);
  std::cerr << "codrive optimize: " << track.name() << ", " << track.length() << " m, ds " << o.ds_m << " m\n";
  planning::TroSettings settings = troSettingsFrom(o.tro);
  settings.vmax_mps = o.tv.vmax_mps;
  const planning::TroResult tro = planning::solveTro(vehicle, planning::samplePath(track, o.ds_m), settings);
  std::cerr << "codrive optimize: " << tro.solver << " " << tro.status << " after " << tro.iterations << " iterations, "
            << tro.solve_time_s << " s; lap time " << tro.lap_time_s << " s\n";
  if (tro.x.empty()) {
    std::cerr << "codrive: error: trajectory optimisation returned no solution (" << tro.status << ")\n";
    return 3;
  }
  const planning::Raceline line = planning::makeRaceline(tro, track);
  report::writeRacelineCsv(line, o.out + "/raceline.csv");
  report::writeRacelineTum(line, o.out + "/raceline_tum.csv");
  const planning::TroAccuracy accuracy = planning::troAccuracy(vehicle, tro);
  std::cerr << "codrive optimize: " << planning::troAccuracyText(accuracy) << "\n";
  // the line against the cones of the map: the body's smallest clearance to any of them
  nlohmann::json sections = nlohmann::json::object();
  if (track.mapReport()) sections["map"] = report::mapReportJson(*track.mapReport());
  if (cones) {
    const track::ConeIndex index(track::worldCones(*cones));
    if (const auto c = planning::racelineClearance(line, {vehicle.corner_length_m, vehicle.corner_width_m}, index)) {
      sections["clearance"] = report::clearanceJson(*c);
      std::cerr << "codrive optimize: the body's smallest clearance to a cone is " << c->clearance_m << " m, at s = "
                << c->s_m << " m (" << track::coneClassName(c->cone.cls) << " cone at (" << c->cone.position.x()
                << ", " << c->cone.position.y() << "))\n";
    }
  }
  report::writeTroJson(tro, line, o.out + "/tro.json",
                       troSettingsJson(trackPath(o.tv), track, track_options, vehiclePath(o.tv), vehicle,
                                       troConfigPath(o.tro), settings, o.ds_m),
                       &accuracy, sections);
  report::writeTrackFiles(track, o.tv.track_margin_m, trackPath(o.tv), o.out);
  if (!tro.optimal) {
    std::cerr << "codrive: error: trajectory optimisation did not converge: " << planning::troFailureText(tro) << "\n";
    return 3;
  }
  return 0;
}
}  // namespace

void addOptimizeCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("optimize", "offline trajectory optimisation (TRO) of a track");
  auto o = std::make_shared<OptimizeOptions>();
  addTrackVehicleOptions(sub, o->tv, false);
  sub->add_option("--ds", o->ds_m, "spatial discretisation [m]")->check(CLI::Range(0.05, 10.0))->capture_default_str();
  addTroOptions(sub, o->tro);
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runOptimize(*o); }; });
}

}  // namespace codrive::app
