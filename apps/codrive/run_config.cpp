#include "run_config.hpp"

#include "bundled_tracks.hpp"
#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "data_paths.hpp"

namespace codrive::app {

namespace {

std::string orBundled(const std::string& file, const char* bundled) { return file.empty() ? dataPath(bundled) : file; }

}  // namespace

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
  const YAML::Node vehicle = core::loadYamlFile(f.vehicle);  // once: the planning model and the plant
  c.vehicle = model::vehicleParamsFrom(vehicle, f.vehicle);
  if (vehicle.IsMap() && vehicle["sim"]) c.plant = sim::carParamsFrom(vehicle, f.vehicle);
  c.mpc = planning::loadMpcFile(f.mpc);
  c.llc = control::loadLlcConfig(f.llc);
  c.tro = loadTro(o.tro);
  c.stacks = sim::loadStacks(f.stacks);
  c.scoring = sim::loadScoringSettings(f.scoring);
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
