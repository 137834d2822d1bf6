#include "loop/race_setup.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace codrive::sim {

namespace {

/// The track the stack plans on: its map (the world's file unless told otherwise), with a
/// mapping run's errors when asked.
track::ReferencePath stackTrack(const RaceInputs& in, const track::TrackFile& world_file, const track::TrackOptions& opt) {
  const track::TrackFile& file = in.map ? *in.map : world_file;
  if (!in.map_errors.any()) return track::buildTrack(file, opt);
  if (!file.cones)
    throw InputError(file.text.path, 0, "map errors (" + in.map_errors.describe() + ") need a cone map, not a centre line");
  return track::trackFromCones(track::perturbConeMap(*file.cones, in.map_errors, in.map_seed), opt);
}

}  // namespace

RaceSetup prepareRace(const RaceInputs& in) {
  if (in.stack.name.empty()) throw std::invalid_argument("prepareRace: no stack given (loadStack)");
  if (!in.track) throw std::invalid_argument("prepareRace: no track given");
  RaceSetup r;
  r.planning_grip_1 = in.stack.planning_grip_1;
  r.stack = in.stack;
  r.vehicle = planning::withPlanningGrip(in.vehicle, r.planning_grip_1);
  r.mpc = in.mpc.mpc;
  r.mpc.vmax_mps = in.vmax_mps;
  r.emergency = in.mpc.emergency;
  r.grip = in.mpc.grip;
  track::TrackOptions opt;
  opt.safety_margin_m = std::isnan(in.track_margin_m) ? in.stack.track_margin_m : in.track_margin_m;
  const track::TrackFile& world_file = *in.track;
  r.world = worldOf(world_file);
  r.track = std::make_shared<const track::ReferencePath>(stackTrack(in, world_file, opt));
  r.track_name = r.track->name();
  r.track_margin_m = opt.safety_margin_m;
  r.track_options = opt;
  planning::TroSettings tro = in.tro;
  tro.vmax_mps = in.vmax_mps;
  tro.torque_vectoring = in.stack.torque_vectoring;
  r.tro_settings = tro;
  r.tro = planning::solveTro(r.vehicle, planning::samplePath(*r.track, in.ds_m), tro);
  if (!r.tro.optimal)
    throw SolverError(r.tro.solver, r.tro.status, "trajectory optimisation failed: " + planning::troFailureText(r.tro));
  r.line = planning::makeRaceline(r.tro, *r.track);
  return r;
}

}  // namespace codrive::sim
