#pragma once
#include <algorithm>
// MPC-Curv at its rate (40 Hz): the newest estimate in the centre-line frame becomes the MPC's
// initial state; the plan, the LLC targets made from it and what the safety layer needs to
// judge it (solve outcome, the predicted poses) go out as one PlanMessage.
//
// Two ways of handling the loop's latency: the full stack plans from the estimate as it is and
// its LLC shifts the targets by the system delay; the paper's baseline (vazquez2020) predicts the
// estimate forward from its time stamp to when the plan acts (the stack's MPC computation time
// after the tick) with the planning model and the previous plan's inputs
// (planning/state_predictor), so the plan's first stage is the state when its first input acts,
// and stamps the plan with that time. The latency the stamp does not show stays unpredicted,
// as on a car.
#include <memory>

#include "planning/grip_observer.hpp"
#include "planning/mpc_curv.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"
#include "sim/closed_loop/messages.hpp"

namespace codrive::sim {

/// The latency the baseline's MPC predicts over: from the estimate's stamp to computation_s
/// after the tick; predict = false (the full stack): none. computation_s is the stack's own
/// figure (MpcSettings::computation_delay_s), not the plant's: in a study the car's own latencies
/// differ from what the stack was set up for.
struct LatencyPrediction {
  bool predict = false;
  /// MPC tick -> its first input acts: the stack's configured delay, under --mpc-delay measured
  /// too (the stack knows its budget, not how long the next solve will take)
  double computation_s = 0.0;
};

class MpcComponent final : public Component {
 public:
  MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
               const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
               Link<VehicleState>& estimate, Link<PlanMessage>& plan, const LatencyPrediction& latency = {},
               const planning::GripCorrectionSettings& grip = {});
  /// The grip observers' factors in force (1: the model's grip).
  double brakingGripFactor() const { return braking_grip_.factor(); }
  double lateralGripFactor() const { return overallGripFactor(); }
  void step(double t_s) override;

 private:
  model::VehicleParams vehicle_;
  planning::MpcSettings settings_;
  std::shared_ptr<const track::ReferencePath> track_;
  planning::MpcCurv mpc_;
  LatencyPrediction latency_;
  Link<VehicleState>& estimate_;
  Link<PlanMessage>& plan_link_;
  PlanMessage message_;
  planning::GripObserver braking_grip_;
  planning::GripObserver lateral_grip_;
  planning::TyreGripObserver tyre_grip_;
  /// the overall factor in force: the larger of the two observers'
  double overallGripFactor() const { return std::max(lateral_grip_.factor(), tyre_grip_.factor()); }
  double t_last_s_ = 0.0;
  double s_est_m_ = 0.0;
  bool have_plan_ = false;
};

}  // namespace codrive::sim
