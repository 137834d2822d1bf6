#include "planning/emergency_planner.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::planning {

EmergencyPlanner::EmergencyPlanner(const model::VehicleParams& vehicle, const EmergencySettings& settings)
    : vehicle_(vehicle), settings_(settings) {}

TargetTrajectory EmergencyPlanner::plan(double t_s, const track::ReferencePath& track, double s_m, double n_m,
                                        double mu_rad, double vx_mps) const {
  TargetTrajectory t;
  const int steps = static_cast<int>(std::ceil(settings_.horizon_s / settings_.dt_s));
  const double l = vehicle_.wheelbase_m();
  double v = std::max(vx_mps, 0.0), s = s_m, n = n_m, mu = mu_rad;
  double delta_prev = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double kappa = track.curvature(s);
    const double delta = std::clamp(std::atan(l * kappa) - settings_.gain_n_radpm * n - settings_.gain_mu_1 * mu,
                                    -vehicle_.delta_max_rad, vehicle_.delta_max_rad);
    // brake down to the crawl speed, or pull gently back up to it (never stand still off line)
    const double braking = v > settings_.min_speed_mps ? settings_.decel_mps2 : -0.5 * (settings_.min_speed_mps - v) / 0.5;
    double r = v * std::tan(delta) / l;
    // never ask for more lateral acceleration than the tyres give at low load
    const double r_max = settings_.lateral_accel_mps2 / std::max(v, 1.0);
    r = std::clamp(r, -r_max, r_max);
    const double delta_cmd = std::atan(r * l / std::max(v, 1.0));
    t.t_s.push_back(t_s + k * settings_.dt_s);
    t.ax_mps2.push_back(-braking);
    t.vx_mps.push_back(v);
    t.r_radps.push_back(r);
    t.delta_rad.push_back(std::abs(r) < r_max ? delta : delta_cmd);
    t.ddelta_radps.push_back(k == 0 ? 0.0 : (t.delta_rad.back() - delta_prev) / settings_.dt_s);
    t.fm_n.push_back(-0.5 * vehicle_.mass_kg * braking);
    t.mtv_nm.push_back(0.0);
    delta_prev = t.delta_rad.back();
    // kinematic prediction of the pose for the next sample
    const double sdot = v * std::cos(mu) / std::max(1.0 - n * kappa, 0.2);
    n += v * std::sin(mu) * settings_.dt_s;
    mu += (r - kappa * sdot) * settings_.dt_s;
    s += sdot * settings_.dt_s;
    v = v > settings_.min_speed_mps ? std::max(settings_.min_speed_mps, v - braking * settings_.dt_s)
                                    : std::min(settings_.min_speed_mps, v - braking * settings_.dt_s);
  }
  return t;
}

}  // namespace codrive::planning
