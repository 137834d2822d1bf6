#include "sim/car/estimator.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

Estimator::Estimator(const SensorParams& params, std::uint64_t seed, double unstamped_latency_s)
    : params_(params), seed_(seed), unstamped_latency_s_(std::max(unstamped_latency_s, 0.0)), rng_(seed) {
  reset();
}

void Estimator::reset() {
  rng_.seed(seed_);
  unit_normal_.reset();
  estimate_ = VehicleState{};
  vx_filtered_mps_ = vy_filtered_mps_ = 0.0;
  last_measured_s_ = 0.0;
  started_ = false;
  // the biases start from their stationary distribution: the car was powered up long before
  bias_vx_mps_ = params_.noise_enabled ? std::clamp(gauss(params_.vx_bias_sigma_mps), -3.0 * params_.vx_bias_sigma_mps,
                                                    3.0 * params_.vx_bias_sigma_mps)
                                       : 0.0;
  bias_vy_mps_ = params_.noise_enabled ? std::clamp(gauss(params_.vy_bias_sigma_mps), -3.0 * params_.vy_bias_sigma_mps,
                                                    3.0 * params_.vy_bias_sigma_mps)
                                       : 0.0;
}

double Estimator::gauss(double sigma) { return sigma > 0.0 ? sigma * unit_normal_(rng_) : 0.0; }

double Estimator::drift(double bias, double sigma, double dt_s) {
  if (!(sigma > 0.0)) return 0.0;
  const double a = std::exp(-dt_s / params_.bias_correlation_time_s);
  const double next = a * bias + gauss(sigma * std::sqrt(std::max(0.0, 1.0 - a * a)));
  return std::clamp(next, -3.0 * sigma, 3.0 * sigma);
}

const VehicleState& Estimator::update(const VehicleState& truth) {
  const SensorParams& p = params_;
  if (!p.noise_enabled) {
    estimate_ = truth;
    estimate_.t_s += unstamped_latency_s_;
    return estimate_;
  }
  const double dt_s = started_ ? std::max(truth.t_s - last_measured_s_, 0.0) : 0.0;
  last_measured_s_ = truth.t_s;
  VehicleState m = truth;
  m.t_s += unstamped_latency_s_;
  m.x_m += gauss(p.noise_pos_m);
  m.y_m += gauss(p.noise_pos_m);
  m.psi_rad += gauss(p.noise_yaw_rad);
  const double vx_measured = m.vx_mps + gauss(p.noise_vel_mps);
  const double vy_measured = m.vy_mps + gauss(p.noise_vel_mps);
  m.r_radps += gauss(p.noise_yaw_rate_radps) + p.yaw_rate_bias_radps;
  m.ax_mps2 += gauss(p.noise_acc_mps2) + p.ax_bias_mps2;
  m.ay_mps2 += gauss(p.noise_acc_mps2);
  m.delta_rad += gauss(p.noise_delta_rad);
  m.ddelta_radps += gauss(p.noise_ddelta_radps);
  for (double& w : m.omega_radps) w += gauss(p.noise_omega_radps);

  // velocity estimate: low-pass of the noisy measurement (exact first-order step), plus bias
  if (!started_) {
    vx_filtered_mps_ = vx_measured;
    vy_filtered_mps_ = vy_measured;
  } else {
    const double blend =
        p.velocity_filter_time_s > 0.0 ? 1.0 - std::exp(-dt_s / p.velocity_filter_time_s) : 1.0;
    vx_filtered_mps_ += (vx_measured - vx_filtered_mps_) * blend;
    vy_filtered_mps_ += (vy_measured - vy_filtered_mps_) * blend;
    bias_vx_mps_ = drift(bias_vx_mps_, p.vx_bias_sigma_mps, dt_s);
    bias_vy_mps_ = drift(bias_vy_mps_, p.vy_bias_sigma_mps, dt_s);
  }
  m.vx_mps = vx_filtered_mps_ + bias_vx_mps_;
  m.vy_mps = vy_filtered_mps_ + bias_vy_mps_ + p.vy_bias_mps;
  started_ = true;
  estimate_ = m;
  return estimate_;
}

}  // namespace codrive::sim
