#include "sim/closed_loop/race_setup.hpp"

#include <stdexcept>

namespace codrive::sim {

RaceSetup prepareRace(const RaceInputs& in) {
  RaceSetup r;
  r.vehicle = model::loadVehicleParams(in.vehicle_file);
  r.mpc = planning::loadMpcSettings(in.mpc_file);
  r.mpc.vmax_mps = in.vmax_mps;
  r.emergency = planning::loadEmergencySettings(in.mpc_file, r.mpc.reinit_after_failures);
  r.grip = planning::loadGripObserverSettings(in.mpc_file);
  track::TrackOptions opt;
  opt.safety_margin_m = in.track_margin_m;
  r.track = std::make_shared<const track::ReferencePath>(track::loadTrack(in.track_file, opt));
  r.track_name = r.track->name();
  r.track_margin_m = in.track_margin_m;
  r.track_options = opt;
  planning::TroSettings tro;
  tro.vmax_mps = in.vmax_mps;
  tro.torque_vectoring = in.torque_vectoring;
  tro.solver = in.tro_solver;
  r.tro_settings = tro;
  r.tro = planning::solveTro(r.vehicle, planning::samplePath(*r.track, in.ds_m), tro);
  if (!r.tro.optimal) throw std::runtime_error("trajectory optimisation failed: " + planning::troFailureText(r.tro));
  r.line = planning::makeRaceline(r.tro, *r.track);
  return r;
}

}  // namespace codrive::sim
