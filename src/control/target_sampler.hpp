#pragma once
// Turns the MPC's predicted trajectory (40 Hz, absolute time stamps) into LLC targets at 200 Hz:
// linear interpolation between the MPC samples, evaluated at t + delay_shift_s so the targets
// lead by the delay of the actuators and estimation. When no fresh trajectory arrives the last
// one is followed while it lasts; past its end (or without any trajectory) the targets become a
// controlled slow-down, flagged as fallback, so the targets are always defined.
#include <cstddef>
#include <vector>

#include "core/signals.hpp"
#include "control/unset.hpp"

namespace codrive::control {

struct TargetSamplerParams {
  double delay_shift_s = kUnset;        ///< targets are taken at t + shift (the system delay)
  double fallback_decel_mps2 = kUnset;  ///< slow-down deceleration past the trajectory's end
  double fallback_stop_speed_mps = kUnset;  ///< below this speed the slow-down fades to zero
};

/// The targets the LLC tracks at one tick.
struct LlcTargets {
  double ax_mps2 = 0.0;
  double vx_mps = 0.0;
  double r_radps = 0.0;
  double delta_rad = 0.0;
  double ddelta_radps = 0.0;
  double fm_n = 0.0;     ///< planner's motor force per axle (0 in fallback)
  double mtv_nm = 0.0;   ///< planner's torque-vectoring moment (0 in fallback)
  bool fallback = false;                ///< true: no valid trajectory covers the sample time
};

class TargetSampler {
 public:
  /// Throws InputError for non-finite or negative parameters.
  explicit TargetSampler(const TargetSamplerParams& params, std::size_t capacity = 256);

  /// Replaces the trajectory. A malformed one (length mismatch, non-increasing or non-finite
  /// times, non-finite values) is rejected and the previous one kept: returns false.
  /// fm_n and mtv_nm may be left empty (read as zero). Reuses its storage, so trajectories up
  /// to the capacity do not allocate.
  bool setTrajectory(const TargetTrajectory& trajectory);
  void clear();

  /// Targets for control time t_s at the current speed vx_mps (used by the slow-down).
  LlcTargets sample(double t_s, double vx_mps) { return sample(t_s, vx_mps, params_.delay_shift_s); }
  /// The same with another delay shift (>= 0) than the configured one.
  LlcTargets sample(double t_s, double vx_mps, double delay_shift_s);

  bool hasTrajectory() const { return !trajectory_.empty(); }
  const TargetSamplerParams& params() const { return params_; }

 private:
  LlcTargets fallback(double vx_mps) const;

  TargetSamplerParams params_;
  TargetTrajectory trajectory_;
  std::size_t cursor_ = 0;  ///< segment of the last sample (ticks move forward in time)
};

}  // namespace codrive::control
