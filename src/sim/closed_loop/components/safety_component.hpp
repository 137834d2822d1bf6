#pragma once
// The safety layer, run after each MPC tick: it reads the MPC's plan message and hands the LLC
// either the MPC's targets or the emergency planner's slow-down (planning::EmergencyPlanner).
// It takes over when the MPC has failed failed_ticks times in a row, or (when enabled by
// predicted_excess_m) when a plan from a pose inside the track leaves it (inside: the estimated
// pose the MPC started from, as a car can know it); a take-over lasts at least hold_s, then the
// MPC gets the car back unless it is still failing.
#include <memory>

#include "planning/emergency_planner.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"
#include "sim/closed_loop/messages.hpp"

namespace codrive::sim {

struct BodyGeometry {
  double edge_margin_m = 0.0;   ///< added back to the path's widths: the real edges
  double corner_length_m = 0.0;
  double corner_width_m = 0.0;
};

class SafetyComponent final : public Component {
 public:
  SafetyComponent(const model::VehicleParams& vehicle, std::shared_ptr<const track::ReferencePath> track,
                  const BodyGeometry& body, Link<PlanMessage>& plan, Link<TargetsMessage>& targets);
  void step(double t_s) override;

 private:
  planning::EmergencyPlanner emergency_;
  std::shared_ptr<const track::ReferencePath> track_;
  BodyGeometry body_;
  Link<PlanMessage>& plan_;
  Link<TargetsMessage>& targets_;
  TargetsMessage message_;
  std::uint64_t plans_seen_ = 0;
  bool in_emergency_ = false;
  double emergency_until_s_ = -1.0;
};

}  // namespace codrive::sim
