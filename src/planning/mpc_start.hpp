#pragma once
// Where MPC-Curv's plan starts from an estimate. F_M is the planner's own virtual input: it is
// continued from the previous plan, never measured. Two ways of handling the loop's latency: the
// full stack plans from the estimate as it is and its LLC shifts the targets by the system delay;
// the paper's baseline (vazquez2020) predicts the estimate forward from its stamp to when the plan
// acts (the stack's MPC computation time after the tick) with the planning model and the previous
// plan's inputs (planning/state_predictor), so the plan's first stage is the state when its first
// input acts. The latency the stamp does not show stays unpredicted, as on a car.
#include "planning/mpc_curv.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {

/// The latency MPC-Curv predicts over: from the estimate's stamp to computation_s after the tick;
/// predict = false (the full stack): none. computation_s is the stack's own figure
/// (MpcSettings::computation_delay_s), not the plant's: in a study the car's own latencies differ
/// from what the stack was set up for.
struct LatencyPrediction {
  bool predict = false;
  /// MPC tick -> its first input acts: the stack's configured delay, under --mpc-delay measured
  /// too (the stack knows its budget, not how long the next solve will take)
  double computation_s = 0.0;
};

/// The estimate in the centre-line frame, as measured at its stamp.
struct MeasuredState {
  double t_s = 0.0;  ///< the estimate's stamp
  double s_m = 0.0;
  model::State x = model::State::Zero();  ///< n, mu, v_x, v_y, r and delta measured; F_M unused
};

/// MPC-Curv's initial state at tick t_s. prev: MpcCurv's plan in force; have_plan: whether it
/// has made one yet.
MpcEstimate mpcStart(const model::VehicleParams& vehicle, const MpcSettings& settings, const track::ReferencePath& track,
                     const MpcPlan& prev, bool have_plan, double t_s, const MeasuredState& measured,
                     const LatencyPrediction& latency);

}  // namespace codrive::planning
