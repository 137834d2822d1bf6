#pragma once
// MPC-Curv at its rate (40 Hz): the newest estimate in the centre-line frame becomes the MPC's
// initial state; the plan, the LLC targets made from it and what the safety layer needs to
// judge it (solve outcome, predicted excess over the edges) go out as one PlanMessage.
#include <memory>

#include "planning/mpc_curv.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"
#include "sim/closed_loop/messages.hpp"

namespace codrive::sim {

class MpcComponent final : public Component {
 public:
  MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
               const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
               Link<VehicleState>& estimate, Link<PlanMessage>& plan);
  void step(double t_s) override;

 private:
  model::VehicleParams vehicle_;
  planning::MpcSettings settings_;
  std::shared_ptr<const track::ReferencePath> track_;
  planning::MpcCurv mpc_;
  Link<VehicleState>& estimate_;
  Link<PlanMessage>& plan_link_;
  PlanMessage message_;
  double s_est_m_ = 0.0;
  bool have_plan_ = false;
};

/// Largest predicted excess over the track edges in the first `stages` stages of a plan [m].
double predictedExcess_m(const model::VehicleParams& vehicle, const planning::MpcPlan& plan,
                         const track::ReferencePath& track, int stages);

}  // namespace codrive::sim
