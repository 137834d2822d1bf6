#include "study/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/corner_design.hpp"

namespace codrive::study {

namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from the top 53 bits: the same numbers with every standard library.
double unit(std::uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

}  // namespace

double RunDraw::value(const std::string& name) const {
  for (const auto& [n, v] : values)
    if (n == name) return v;
  throw std::logic_error("no drawn value '" + name + "'");
}

RunDraw drawRun(const StudyConfig& config, std::uint64_t seed, int id) {
  // the stream's start mixes the seed and the run's id, so neighbouring (seed, id) pairs are unrelated
  std::uint64_t key = seed;
  std::uint64_t state = splitmix64(key) ^ (static_cast<std::uint64_t>(id) * 0xD1B54A32D192ED03ull);
  RunDraw d;
  d.id = id;
  d.noise_seed = splitmix64(state);
  for (const std::string& name : rangeNames()) {
    const Range& r = config.range(name);
    d.values.emplace_back(name, r.min + (r.max - r.min) * unit(state));
  }
  return d;
}

RunDraw cornerRun(const StudyConfig& config, std::uint64_t seed, int id, int runs) {
  RunDraw d = drawRun(config, seed, id);  // its noise seed
  int factor = 0;
  for (auto& [name, value] : d.values) {
    const Range& r = config.range(name);
    value = r.varies() ? (cornerLevel(runs, id, factor++) > 0 ? r.max : r.min) : r.min;
  }
  return d;
}

double nominalValue(const std::string& name, const sim::CarParams& nominal) {
  if (name == "load_sensitivity_1") return nominal.tyre.load_sensitivity_1;
  if (name == "steering_dead_time_s") return nominal.delays.steering_s;
  if (name == "sensor_latency_s") return nominal.delays.sensors_s;
  if (name == "sensor_unstamped_latency_s") return nominal.delays.sensors_unstamped_s;
  if (name == "torque_bus_latency_s") return nominal.delays.torque_bus_s;
  if (name == "mpc_computation_time_s") return nominal.delays.mpc_computation_s;
  if (name == "sensor_noise_scale_1") return 1.0;
  return 0.0;
}

sim::CarParams perturbedPlant(const sim::CarParams& nominal, const RunDraw& d, const StudyConfig& config) {
  sim::CarParams p = nominal;
  p.chassis.mass_kg *= 1.0 + d.value("mass_rel_1");
  p.chassis.yaw_inertia_kgm2 *= 1.0 + d.value("yaw_inertia_rel_1");
  const double mu = 1.0 + d.value("peak_friction_rel_1");
  p.tyre.longitudinal.d_1 *= mu;
  p.tyre.lateral.d_1 *= mu;
  p.tyre.load_sensitivity_1 = d.value("load_sensitivity_1");
  const double shift = d.value("cog_shift_m");  // forward: closer to the front axle
  p.chassis.lf_m -= shift;
  p.chassis.lr_m += shift;
  p.aero.lift_coeff_ns2pm2 *= 1.0 + d.value("lift_rel_1");
  p.delays.steering_s = d.value("steering_dead_time_s");
  p.delays.sensors_s = d.value("sensor_latency_s");
  // the part of it the estimate's stamp does not show: at most all of it
  p.delays.sensors_unstamped_s = std::min(d.value("sensor_unstamped_latency_s"), p.delays.sensors_s);
  // the tyre's shape, both directions: C kept where the curve has a peak and stays positive
  // beyond it, E below 1 (the loader's bounds)
  for (sim::MagicFormulaParams* mf : {&p.tyre.longitudinal, &p.tyre.lateral}) {
    mf->b_1 *= 1.0 + d.value("tyre_b_rel_1");
    mf->c_1 = std::clamp(mf->c_1 * (1.0 + d.value("tyre_c_rel_1")), 1.0001, 1.9999);
    mf->e_1 = std::min(mf->e_1 + d.value("tyre_e_shift_1"), 0.99);
  }
  p.tyre.relaxation_length_long_m *= 1.0 + d.value("relaxation_length_long_rel_1");
  p.tyre.relaxation_length_lat_m *= 1.0 + d.value("relaxation_length_lat_rel_1");
  p.steering.rate_max_radps *= 1.0 + d.value("steering_rate_rel_1");
  p.steering.natural_frequency_radps *= 1.0 + d.value("steering_bandwidth_rel_1");
  p.delays.torque_bus_s = d.value("torque_bus_latency_s");
  p.powertrain.torque_time_constant_s *= 1.0 + d.value("motor_time_constant_rel_1");
  p.delays.mpc_computation_s = config.mpc_computation_delay == "off" ? 0.0 : d.value("mpc_computation_time_s");
  // every random error of the estimator: the white noise and the drifting biases' sigma
  sim::SensorParams& s = p.sensors;
  const double noise = d.value("sensor_noise_scale_1");
  for (double* sigma : {&s.noise_pos_m, &s.noise_yaw_rad, &s.noise_vel_mps, &s.noise_yaw_rate_radps, &s.noise_acc_mps2,
                        &s.noise_delta_rad, &s.noise_ddelta_radps, &s.noise_omega_radps, &s.vx_bias_sigma_mps,
                        &s.vy_bias_sigma_mps})
    *sigma *= noise;
  s.yaw_rate_bias_radps += d.value("yaw_rate_bias_radps");
  s.vy_bias_mps += d.value("vy_bias_mps");
  s.ax_bias_mps2 += d.value("ax_bias_mps2");
  p.aero.balance_front_1 = std::clamp(p.aero.balance_front_1 + d.value("aero_balance_shift_1"), 0.0, 1.0);
  p.aero.drag_coeff_ns2pm2 *= 1.0 + d.value("drag_rel_1");
  p.powertrain.charge_power_max_w *= 1.0 + d.value("charge_power_rel_1");
  return p;
}

track::MapErrors mapErrorsOf(const RunDraw& d) {
  track::MapErrors e;
  e.noise_m = d.value("map_noise_m");
  e.missing_share = d.value("map_missing_share_1");
  e.duplicate_share = d.value("map_duplicate_share_1");
  e.colour_errors = static_cast<int>(std::lround(d.value("map_colour_errors")));
  return e;
}

}  // namespace codrive::study
