#include "planning/grip_observers.hpp"

#include <cmath>
#include <limits>

#include "core/time_bracket.hpp"

namespace codrive::planning {

namespace {

/// What a plan predicted for time t_s: its a_x, its v_x r (the lateral acceleration of a steady
/// corner) and its v_x (NaN outside it).
struct PlannedAcceleration {
  double ax_mps2 = std::numeric_limits<double>::quiet_NaN();
  double vr_mps2 = std::numeric_limits<double>::quiet_NaN();
  double vx_mps = std::numeric_limits<double>::quiet_NaN();
};
PlannedAcceleration plannedAt(const TargetTrajectory& t, double t_s) {
  const core::TimeBracket b = core::bracket(t.t_s, t_s);
  if (!b.valid) return {};
  return {b.at(t.ax_mps2), b.at(t.vx_mps) * b.at(t.r_radps), b.at(t.vx_mps)};
}

}  // namespace

void GripObservers::update(const model::VehicleParams& vehicle, double dt_s, const TargetTrajectory& planned_targets,
                           double t_s, const Measured& m) {
  const PlannedAcceleration planned = plannedAt(planned_targets, t_s);
  // the plans' limits at the speed, with the factors they were made with: lambda / the overall
  // factor for the combined acceleration, and of it the braking factor's share for braking
  const double overall_now = overall();
  const double overall_limit = gripLimit_mps2(vehicle, planned.vx_mps) / overall_now;
  braking_.update(dt_s, -planned.ax_mps2, -m.ax_mps2, overall_limit / braking_.factor());
  // the IMU's combined acceleration, not v_x r: the yaw loop holds r on the plan's while a car
  // short of grip slides wide
  lateral_.update(dt_s, std::hypot(planned.ax_mps2, planned.vr_mps2), std::hypot(m.ax_mps2, m.ay_mps2), overall_limit,
                  overall_now);
  tyre_.update(vehicle, dt_s, m.vx_mps, m.vy_mps, m.r_radps, m.delta_rad, m.ax_mps2, m.ay_mps2);
}

}  // namespace codrive::planning
