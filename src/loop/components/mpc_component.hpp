#pragma once
// MPC-Curv at its rate (40 Hz), on the loop's messages: the newest estimate in the centre-line
// frame becomes the plan's start (planning/mpc_start: F_M continued, the baseline's latency
// predicted), the grip observers (planning/grip_observers) compare the plan in force with what the
// car measured, and the plan, the LLC targets made from it and what the safety layer needs to
// judge it (solve outcome, the predicted poses) go out as one PlanMessage.
#include <memory>

#include "planning/grip_observers.hpp"
#include "planning/mpc_curv.hpp"
#include "planning/mpc_start.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

using planning::LatencyPrediction;

class MpcComponent final : public Component {
 public:
  MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
               const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
               Receiver<VehicleState>& estimate, Sender<PlanMessage>& plan, const LatencyPrediction& latency = {},
               const planning::GripCorrectionSettings& grip = {});
  /// The grip observers' factors in force (1: the model's grip).
  double brakingGripFactor() const { return grip_.braking(); }
  double lateralGripFactor() const { return grip_.overall(); }
  void step(double t_s) override;

 private:
  model::VehicleParams vehicle_;
  planning::MpcSettings settings_;
  std::shared_ptr<const track::ReferencePath> track_;
  planning::MpcCurv mpc_;
  LatencyPrediction latency_;
  Receiver<VehicleState>& estimate_;
  Sender<PlanMessage>& plan_link_;
  PlanMessage message_;
  planning::GripObservers grip_;
  double t_last_s_ = 0.0;
  double s_est_m_ = 0.0;
  bool have_plan_ = false;
};

}  // namespace codrive::sim
