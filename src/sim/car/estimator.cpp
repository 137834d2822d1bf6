#include "sim/car/estimator.hpp"

namespace codrive::sim {

Estimator::Estimator(const SensorParams& params, std::uint64_t seed, double min_record_period_s)
    : params_(params),
      seed_(seed),
      rng_(seed),
      delayed_(params.latency_s, min_record_period_s, VehicleState{}) {}

void Estimator::reset() {
  rng_.seed(seed_);
  unit_normal_.reset();
  delayed_.reset(VehicleState{});
  has_record_ = false;
}

double Estimator::gauss(double sigma) { return sigma > 0.0 ? sigma * unit_normal_(rng_) : 0.0; }

void Estimator::record(const VehicleState& truth) {
  VehicleState m = truth;
  if (params_.noise_enabled) {
    const SensorParams& p = params_;
    m.x_m += gauss(p.noise_pos_m);
    m.y_m += gauss(p.noise_pos_m);
    m.psi_rad += gauss(p.noise_yaw_rad);
    m.vx_mps += gauss(p.noise_vel_mps);
    m.vy_mps += gauss(p.noise_vel_mps);
    m.r_radps += gauss(p.noise_yaw_rate_radps);
    m.ax_mps2 += gauss(p.noise_acc_mps2);
    m.ay_mps2 += gauss(p.noise_acc_mps2);
    m.delta_rad += gauss(p.noise_delta_rad);
    m.ddelta_radps += gauss(p.noise_ddelta_radps);
    for (double& w : m.omega_radps) w += gauss(p.noise_omega_radps);
  }
  // The first measurement stands in for the time before the latency has elapsed.
  if (!has_record_) delayed_.reset(m);
  has_record_ = true;
  delayed_.push(m.t_s, m);
}

VehicleState Estimator::estimate() const { return delayed_.output(); }

}  // namespace codrive::sim
