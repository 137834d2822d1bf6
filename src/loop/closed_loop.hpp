#pragma once
// The closed loop, on one executor whatever the plant (components/, observers/).
//
// runOnCar: the full closed loop on the four-wheel simulator, multi-rate as on the car:
//   MPC-Curv 40 Hz -> LLC 200 Hz -> motor controller with traction control 1 kHz -> car 1 kHz,
// the controllers seeing the estimator's delayed, noisy state; a safety layer hands the LLC a
// stop when the MPC fails or stops planning, a plan leaves the track, the car departs from its
// plans or the estimate is not finite, stops coming or jumps. The race's
// stack (RaceSetup::stack, config/stacks.yaml) chooses the LLC, torque vectoring and the aids:
// the baseline LLC is the paper's baseline's (vazquez2020): the MPC starting from the state
// predicted from the estimate's stamp over the stack's computation time, and the steering-based
// LLC holding the MPC's first input until the next solve. Only the plant
// side reads the vehicle file's sim: section; the controllers know their own files and what the
// messages carry.
//
// Each of these is a component (components/) with one step(t) at its rate; they exchange value
// messages (messages.hpp) over links that hold each link's latency (loop_links.hpp, from the
// vehicle file's sim.delays and LoopOptions::mpc_delay); an executor (executor.hpp) runs them.
// Laps, figures and the log are observers (observers/) of the links, not part of any controller.
#include "control/llc_config.hpp"
#include "loop/loop_options.hpp"
#include "loop/race_setup.hpp"
#include "loop/run_summary.hpp"

namespace codrive::sim {

/// The car's side of a run, as the caller read it.
struct CarInputs {
  /// The plant: the vehicle file's sim: section, or a perturbed car (codrive study). The plant
  /// side alone reads it: the stack knows its own settings and what its messages carry.
  CarParams plant;
  control::LlcConfig llc;  ///< the LLC's and motor controller's gains (config/llc.yaml)
};

RunSummary runOnCar(const RaceSetup& race, const CarInputs& car, const LoopOptions& options);

/// The idealised closed loop (--plant model): MPC-Curv drives its own planning model
/// (ModelPlantComponent), its inputs applied at once, no LLC, no estimator (the MPC sees the
/// model's exact state), no delays; the same observers and summary as on the car.
RunSummary runOnModel(const RaceSetup& race, const LoopOptions& options);

}  // namespace codrive::sim
