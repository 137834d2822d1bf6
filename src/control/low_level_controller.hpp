#pragma once
// Common interface of the 200 Hz low-level controllers (the paper's LLC and the baseline), so
// the closed loop can swap them, and the per-tick diagnostics both report for logging.
#include <array>

#include "control/target_sampler.hpp"
#include "core/signals.hpp"

namespace codrive::control {

struct LlcDiagnostics {
  double t_s = 0.0;
  LlcTargets targets;                 ///< targets used this tick (after up-sampling and shift)
  double yaw_moment_demand_nm = 0.0;  ///< tau_z asked of the allocator
  double yaw_moment_nm = 0.0;         ///< tau_z the wheel torques produce
  double total_torque_demand_nm = 0.0;///< tau_total asked of the allocator
  double total_torque_nm = 0.0;       ///< sum of the wheel torques
  double feedforward_nm = 0.0;        ///< m a_x + q part of tau_total (0 for the baseline)
  double feedback_nm = 0.0;           ///< PID part of tau_total (0 for the baseline)
  double integral_nm = 0.0;           ///< PID integrator
  WheelArray normal_load_n{};         ///< estimated wheel loads
  WheelArray torque_limit_nm{};       ///< per-wheel limit used (torque and power)
  double steering_command_rad = 0.0;
  double delay_shift_s = 0.0;         ///< the targets' lead this tick (the full LLC's adapts to
                                      ///< the measured steering lag; 0 for the baseline)
  bool fallback = false;              ///< targets are the slow-down (no valid trajectory)
  bool total_saturated = false;       ///< the total-torque demand hit the wheels' combined limit
  bool wheel_limited = false;         ///< at least one wheel torque was limited in the split
  std::array<bool, 4> wheel_at_limit{};
  bool steering_saturated = false;    ///< steering command clamped to the limit
};

class LowLevelController {
 public:
  virtual ~LowLevelController() = default;
  /// Accepts a new MPC trajectory; false if it was malformed (the previous one is kept).
  virtual bool setTrajectory(const TargetTrajectory& trajectory) = 0;
  /// One 200 Hz tick at control time t_s with the estimated state. Never throws.
  virtual ActuatorCommand step(double t_s, const VehicleState& estimate) = 0;
  virtual void reset() = 0;
  virtual const LlcDiagnostics& diagnostics() const = 0;
};

}  // namespace codrive::control
