#pragma once
// The shipped race on a track: the bundled vehicle, MPC, TRO and stacks files, as `codrive
// simulate` reads them. Tests change what they study (the vehicle file, the MPC file) on the
// inputs, or take the prepared race without wall-clock cut-offs.
#include <string>

#include "loop/race_setup.hpp"
#include "loop/stack_spec.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::testing {

inline sim::RaceInputs bundledRaceInputs(const std::string& stack = "full",
                                         const std::string& track_file = bundledFile("data/tracks/default_circuit.csv")) {
  sim::RaceInputs in;
  in.track_file = track_file;
  in.vehicle_file = bundledFile("config/vehicle.yaml");
  in.mpc_file = bundledFile("config/mpc.yaml");
  in.tro_file = bundledFile("config/tro.yaml");
  in.stack = sim::loadStack(bundledFile("config/stacks.yaml"), stack);
  return in;
}

/// The race prepared from `in` with no wall-clock cut-off on MPC-Curv: a test's outcome must not
/// depend on the machine's load (the real-time behaviour is measured by bench_mpc).
inline sim::RaceSetup preparedWithoutDeadline(const sim::RaceInputs& in) {
  sim::RaceSetup race = sim::prepareRace(in);
  race.mpc.sqp.time_limit_s = 1.0;
  return race;
}

}  // namespace codrive::testing
