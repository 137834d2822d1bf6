#pragma once
// The paper's low-level controller (200 Hz): tracks the a_x, r and delta the MPC predicts.
//   targets   <- TargetSampler (linear up-sampling, delay shift, slow-down fallback)
//   tau_z     =  K_P (r_target - r)
//   tau_total =  PID(a_x_target - a_x) + m a_x_target + q
//   wheels    <- TorqueAllocator (load-proportional split + torque vectoring, wheel limits)
//   delta_act =  delta_t + K_P (delta_t - delta) + K_D (ddelta_t - ddelta)
//   shift     <- the configured delay shift, moved by the measured steering lag
// Construct once; step() does not allocate and never throws.
#include "control/acceleration_controller.hpp"
#include "control/control_clock.hpp"
#include "control/llc_vehicle.hpp"
#include "control/low_level_controller.hpp"
#include "control/normal_load_estimator.hpp"
#include "control/steering_compensator.hpp"
#include "control/steering_lag_estimator.hpp"
#include "control/target_sampler.hpp"
#include "control/torque_allocator.hpp"
#include "control/yaw_rate_controller.hpp"

namespace codrive::control {

/// Gains of the full LLC (config/llc.yaml, section full:).
struct LlcGains {
  TargetSamplerParams sampler;
  YawRateControllerParams yaw;
  YawGainSchedule yaw_schedule;  ///< off unless a stack has the yaw_gain_schedule aid
  AccelerationControllerParams acceleration;
  SteeringCompensatorParams steering;
  /// The delay shift follows the measured delays: shift = sampler.delay_shift_s + (steering lag
  /// estimate - steering_lag.configured_s) + (estimate age - estimate_age_reference_s), the
  /// configured values being those the shift is tuned for. The MPC plans from the estimate as if
  /// it were current, so its plan runs late by the estimate's age.
  bool adaptive_shift = false;  ///< off unless a stack has the adaptive_delay_shift aid
  double estimate_age_reference_s = kUnset;
  SteeringLagEstimatorParams steering_lag;
  NormalLoadEstimatorParams loads;
};

class Llc final : public LowLevelController {
 public:
  /// Throws InputError for invalid vehicle data or gains.
  Llc(const LlcGains& gains, const LlcVehicle& vehicle);

  bool setTrajectory(const TargetTrajectory& trajectory) override;
  ActuatorCommand step(double t_s, const VehicleState& estimate) override;
  void reset() override;
  const LlcDiagnostics& diagnostics() const override { return diagnostics_; }

 private:
  LlcGains gains_;
  LlcVehicle vehicle_;
  TargetSampler sampler_;
  AccelerationController acceleration_;
  NormalLoadEstimator loads_;
  TorqueAllocator allocator_;
  SteeringLagEstimator steering_lag_;
  ControlClock clock_;
  LlcDiagnostics diagnostics_;
};

}  // namespace codrive::control
