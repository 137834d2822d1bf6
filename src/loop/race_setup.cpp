#include "loop/race_setup.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "planning/mpc_file.hpp"

namespace codrive::sim {

namespace {

/// The track the stack plans on: its map (the world's file unless told otherwise), with a
/// mapping run's errors when asked.
track::ReferencePath stackTrack(const RaceInputs& in, const track::TrackFile& world_file, const track::TrackOptions& opt) {
  const track::TrackFile map_file = in.map_file.empty() ? track::TrackFile{} : track::readTrackFile(in.map_file);
  const track::TrackFile& file = in.map_file.empty() ? world_file : map_file;
  if (!in.map_errors.any()) return track::buildTrack(file, opt);
  if (!file.cones)
    throw InputError(file.text.path, 0, "map errors (" + in.map_errors.describe() + ") need a cone map, not a centre line");
  return track::trackFromCones(track::perturbConeMap(*file.cones, in.map_errors, in.map_seed), opt);
}

}  // namespace

RaceSetup prepareRace(const RaceInputs& in) {
  if (in.stack.name.empty()) throw std::invalid_argument("prepareRace: no stack given (loadStack)");
  RaceSetup r;
  r.planning_grip_1 = in.stack.planning_grip_1;
  r.stack = in.stack;
  r.vehicle = planning::withPlanningGrip(model::loadVehicleParams(in.vehicle_file), r.planning_grip_1);
  const planning::MpcFile mpc_file = planning::loadMpcFile(in.mpc_file);
  r.mpc = mpc_file.mpc;
  r.mpc.vmax_mps = in.vmax_mps;
  r.emergency = mpc_file.emergency;
  r.grip = mpc_file.grip;
  track::TrackOptions opt;
  opt.safety_margin_m = std::isnan(in.track_margin_m) ? in.stack.track_margin_m : in.track_margin_m;
  // read once: the world and, unless told otherwise, the stack's map
  const std::shared_ptr<const track::TrackFile> world_data =
      in.track_data ? in.track_data : std::make_shared<const track::TrackFile>(track::readTrackFile(in.track_file));
  const track::TrackFile& world_file = *world_data;
  r.world = worldOf(world_file);
  r.track = std::make_shared<const track::ReferencePath>(stackTrack(in, world_file, opt));
  r.track_name = r.track->name();
  r.track_margin_m = opt.safety_margin_m;
  r.track_options = opt;
  planning::TroSettings tro = planning::loadTroSettings(in.tro_file);
  tro.vmax_mps = in.vmax_mps;
  tro.torque_vectoring = in.stack.torque_vectoring;
  if (!in.tro_solver.empty()) tro.solver = in.tro_solver;
  r.tro_settings = tro;
  r.tro = planning::solveTro(r.vehicle, planning::samplePath(*r.track, in.ds_m), tro);
  if (!r.tro.optimal)
    throw SolverError(r.tro.solver, r.tro.status, "trajectory optimisation failed: " + planning::troFailureText(r.tro));
  r.line = planning::makeRaceline(r.tro, *r.track);
  return r;
}

}  // namespace codrive::sim
