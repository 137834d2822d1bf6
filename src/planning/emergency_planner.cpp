#include "planning/emergency_planner.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::planning {

namespace {

/// The deceleration that brings speed v down to every corner's speed ahead on the centre line
/// (v^2 = v_corner^2 + 2 a d over the distance d to it; v_corner from the lateral limit) [m/s^2].
double cornerDeceleration_mps2(const track::ReferencePath& track, double s_m, double v_mps, double lateral_mps2,
                               double reach_m) {
  constexpr double kStep_m = 1.0;
  double a = 0.0;
  for (double d = kStep_m; d <= reach_m; d += kStep_m) {
    const double kappa = std::abs(track.curvature(s_m + d));
    const double v_corner_sq = lateral_mps2 / std::max(kappa, 1e-6);
    if (v_mps * v_mps > v_corner_sq) a = std::max(a, (v_mps * v_mps - v_corner_sq) / (2.0 * d));
  }
  return a;
}

}  // namespace

EmergencyPlanner::EmergencyPlanner(const model::VehicleParams& vehicle, const EmergencySettings& settings)
    : vehicle_(vehicle), settings_(settings) {}

TargetTrajectory EmergencyPlanner::plan(double t_s, const track::ReferencePath& track, double s_m, double n_m,
                                        double mu_rad, double vx_mps, std::vector<track::FrenetPose>* poses,
                                        double grip_share_1, double braking_share_1) const {
  EmergencySettings c = settings_;
  const double grip = std::isfinite(grip_share_1) ? std::clamp(grip_share_1, 0.1, 1.0) : 1.0;
  const double braking = std::isfinite(braking_share_1) ? std::clamp(braking_share_1, 0.1, 1.0) : 1.0;
  c.grip_mps2 *= grip;
  c.lateral_accel_mps2 *= grip;
  c.decel_mps2 *= braking;
  TargetTrajectory t;
  const int steps = static_cast<int>(std::ceil(c.horizon_s / c.dt_s));
  const double l = vehicle_.wheelbase_m();
  double v = std::isfinite(vx_mps) ? std::max(vx_mps, 0.0) : 0.0, s = s_m, n = n_m, mu = mu_rad;
  double delta_prev = 0.0;
  if (poses) poses->clear();
  for (int k = 0; k <= steps; ++k) {
    const double kappa = track.curvature(s);
    const double delta = std::clamp(std::atan(l * kappa) - c.gain_n_radpm * n - c.gain_mu_1 * mu,
                                    -vehicle_.delta_max_rad, vehicle_.delta_max_rad);
    // the yaw rate of that steering, within the lateral limit (a hairpin is followed slower,
    // not run straight on)
    const double v_turn = std::max(v, 1.0);
    const double r_max = c.lateral_accel_mps2 / v_turn;
    const double r = std::clamp(v * std::tan(delta) / l, -r_max, r_max);
    const double delta_cmd = std::abs(v * std::tan(delta) / l) <= r_max ? delta : std::atan(r * l / v_turn);
    // braking: firm on a straight, harder where a corner ahead needs it (up to the grip), within
    // what the friction circle leaves beside the lateral acceleration; fading out linearly below
    // the stop speed
    const double ay = v * std::abs(r);
    const double ax_room = std::sqrt(std::max(c.grip_mps2 * c.grip_mps2 - ay * ay, 0.0));
    const double reach_m = v * v / (2.0 * c.decel_mps2) + 1.0;  // the firm stop's distance
    const double wanted = std::max(c.decel_mps2, cornerDeceleration_mps2(track, s, v, c.lateral_accel_mps2, reach_m));
    const double brake = std::min(wanted, ax_room) * std::clamp(v / c.stop_speed_mps, 0.0, 1.0);
    t.t_s.push_back(t_s + k * c.dt_s);
    t.ax_mps2.push_back(-brake);
    t.vx_mps.push_back(v);
    t.r_radps.push_back(r);
    t.delta_rad.push_back(delta_cmd);
    t.ddelta_radps.push_back(k == 0 ? 0.0 : (delta_cmd - delta_prev) / c.dt_s);
    t.fm_n.push_back(-0.5 * vehicle_.mass_kg * brake);  // 2 F_M = m a_x; drag only helps
    t.mtv_nm.push_back(0.0);
    delta_prev = delta_cmd;
    if (poses) poses->push_back({s, n, mu});
    // kinematic prediction of the pose for the next sample
    const double sdot = v * std::cos(mu) / std::max(1.0 - n * kappa, 0.2);
    n += v * std::sin(mu) * c.dt_s;
    mu += (r - kappa * sdot) * c.dt_s;
    s += sdot * c.dt_s;
    v = std::max(v - brake * c.dt_s, 0.0);
  }
  return t;
}

}  // namespace codrive::planning
