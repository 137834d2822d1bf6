#include "optimize_run.hpp"

#include <iostream>

#include "core/error.hpp"
#include "planning/raceline_clearance.hpp"
#include "report/map_json.hpp"
#include "report/output_file.hpp"
#include "report/raceline_writer.hpp"
#include "report/track_writer.hpp"
#include "run_settings.hpp"

namespace codrive::app {

void addOptimizeOptions(CLI::App* sub, OptimizeOptions& o) {
  addTrackVehicleOptions(sub, o.tv, false);
  sub->add_option("--ds", o.ds_m, "spatial discretisation [m]")->check(CLI::Range(0.05, 10.0))->capture_default_str();
  addTroOptions(sub, o.tro);
  sub->add_option("--out", o.out, "output directory (created if missing)");
}

Optimization optimize(const OptimizeOptions& o) {
  AnnouncedTrack announced = announceTrack(o.tv);
  const model::VehicleParams vehicle = loadVehicleFrom(o.tv);
  const track::TrackOptions track_options = trackOptionsFrom(o.tv);
  const std::optional<track::ConeMap>& cones = announced.file.cones;  // for the line's clearance to them
  Optimization r;
  r.track = std::make_shared<const track::ReferencePath>(std::move(announced.track));
  const track::ReferencePath& track = *r.track;
  if (o.ds_m * 8.0 > track.length()) throw InputError("", 0, "--ds is too large for a track of " + std::to_string(track.length()) + " m");
  const bool write = !o.out.empty();
  if (write) report::ensureDirectory(o.out);
  std::cerr << "codrive optimize: " << track.name() << ", " << track.length() << " m, ds " << o.ds_m << " m\n";
  planning::TroSettings settings = loadTro(o.tro);
  settings.vmax_mps = o.tv.vmax_mps;
  r.tro = planning::solveTro(vehicle, planning::samplePath(track, o.ds_m), settings);
  const planning::TroResult& tro = r.tro;
  std::cerr << "codrive optimize: " << tro.solver << " " << tro.status << " after " << tro.iterations << " iterations, "
            << tro.solve_time_s << " s; lap time " << tro.lap_time_s << " s\n";
  if (tro.x.empty()) return r;
  r.line = planning::makeRaceline(tro, track);
  const planning::Raceline& line = *r.line;
  if (write) {
    report::writeRacelineCsv(line, o.out + "/raceline.csv");
    report::writeRacelineTum(line, o.out + "/raceline_tum.csv");
  }
  r.accuracy = planning::troAccuracy(vehicle, tro);
  std::cerr << "codrive optimize: " << planning::troAccuracyText(*r.accuracy) << "\n";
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
  r.tro_json = report::troJson(tro, line,
                               troSettingsJson(trackPath(o.tv), track, track_options, vehiclePath(o.tv), vehicle,
                                               troConfigPath(o.tro), settings, o.ds_m),
                               &*r.accuracy, sections);
  if (write) {
    report::openOutput(o.out + "/tro.json") << r.tro_json.dump(2) << '\n';
    report::writeTrackFiles(track, cones, o.out);
  }
  return r;
}

}  // namespace codrive::app
