#include "run_config.hpp"

#include "bundled_tracks.hpp"
#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "data_paths.hpp"
#include "report/settings_json.hpp"

namespace codrive::app {

namespace {

std::string orBundled(const std::string& file, const char* bundled) { return file.empty() ? dataPath(bundled) : file; }

}  // namespace

YAML::Node readSettingsFile(const std::string& path) { return core::loadYamlFile(path); }

RunConfig loadRunConfig(const RunFileOptions& o, track::TrackFile track) {
  RunConfig c;
  RunFileNames& f = c.files;
  f.track = track.text.path;
  f.map = o.map_file.empty() ? "" : resolveTrackArgument(o.map_file);
  f.vehicle = vehiclePath(o.tv);
  f.mpc = orBundled(o.mpc_file, "config/mpc.yaml");
  f.llc = orBundled(o.llc_file, "config/llc.yaml");
  f.tro = troConfigPath(o.tro);
  f.stacks = orBundled(o.stacks_file, "config/stacks.yaml");
  f.scoring = orBundled(o.scoring_file, "config/scoring.yaml");

  c.track = std::make_shared<const track::TrackFile>(std::move(track));
  if (!f.map.empty()) c.map = std::make_shared<const track::TrackFile>(track::readTrackFile(f.map));
  const YAML::Node vehicle = readSettingsFile(f.vehicle);
  c.vehicle = model::vehicleParamsFrom(vehicle, f.vehicle);
  if (vehicle.IsMap() && vehicle["sim"]) c.plant = sim::carParamsFrom(vehicle, f.vehicle);
  const YAML::Node mpc = readSettingsFile(f.mpc);
  c.mpc = planning::mpcFileFrom(mpc, f.mpc);
  const YAML::Node llc = readSettingsFile(f.llc);
  c.llc = control::llcConfigFrom(llc, f.llc);
  TroFile tro = loadTroFile(o.tro);
  c.tro = tro.settings;
  c.stacks = sim::stacksFrom(readSettingsFile(f.stacks), f.stacks);
  const YAML::Node scoring = readSettingsFile(f.scoring);
  c.scoring = sim::scoringSettingsFrom(scoring, f.scoring);
  c.echo = {report::yamlNodeJson(mpc), report::yamlNodeJson(llc), std::move(tro.values),
            report::yamlNodeJson(scoring)};
  return c;
}

sim::StackSpec stackOf(const RunConfig& c, const std::string& name) {
  return sim::stackNamed(c.stacks, name, c.files.stacks);
}

sim::RaceInputs raceInputsOf(const RunConfig& c, const TrackVehicleOptions& tv, const sim::StackSpec& stack) {
  sim::RaceInputs in;
  in.track = c.track;
  in.map = c.map;
  in.vehicle = c.vehicle;
  in.mpc = c.mpc;
  in.tro = c.tro;
  in.track_margin_m = tv.track_margin_m;
  in.vmax_mps = tv.vmax_mps;
  in.stack = stack;
  return in;
}

sim::CarInputs carInputsOf(const RunConfig& c) {
  if (!c.plant)
    throw InputError(c.files.vehicle, 0, "no sim: section: the four-wheel simulator's car (--plant model needs none)");
  return {*c.plant, c.llc};
}

}  // namespace codrive::app
