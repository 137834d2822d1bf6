#pragma once
// The paper's baseline (the LLC of its reference, vazquez2020): no state tracking and none of
// the paper's low-level adaptations (no target up-sampling, no delay shift, no steering
// compensation). The MPC's first input is applied and held until the next solve: the command is
// the plan's lifted inputs (delta_t, F_M) after the first input has acted for one MPC period,
// i.e. the trajectory at t_0 + T_mpc (its first sample t_0 is when the command acts: the
// baseline's MPC starts from the state predicted over the latency, planning/state_predictor).
//   r_target  = v delta_t / (L + K_us v^2)   (steady-state yaw rate of the steering command)
//   tau_z     = K_P (r_target - r)            (same allocator as the full LLC)
//   tau_total = 2 F_M R                       (MPC's drive force per axle, no a_x tracking)
//   delta_act = delta_t                       (no delay compensation)
// Past the end of the last trajectory (no plan arrives) it brakes as the full LLC's fallback.
#include "control/control_clock.hpp"
#include "control/llc_vehicle.hpp"
#include "control/low_level_controller.hpp"
#include "control/normal_load_estimator.hpp"
#include "control/target_sampler.hpp"
#include "control/torque_allocator.hpp"
#include "control/yaw_rate_controller.hpp"
#include "control/unset.hpp"

namespace codrive::control {

/// Gains of the baseline (config/llc.yaml, section baseline:).
struct BaselineLlcGains {
  /// fallback slow-down only; the delay shift stays 0: shifting is one of the paper's adaptations
  TargetSamplerParams sampler{0.0, kUnset, kUnset};
  YawRateControllerParams yaw;
  double understeer_gradient_rads2pm = kUnset;  ///< K_us in r = v delta / (L + K_us v^2)
  NormalLoadEstimatorParams loads;
};

/// Steady-state yaw rate of a car with understeer gradient K_us at speed v and steering delta.
double steadyStateYawRate_radps(double vx_mps, double delta_rad, double wheelbase_m,
                                double understeer_gradient_rads2pm);

class BaselineLlc final : public LowLevelController {
 public:
  /// hold_s: how long each command is held, the MPC's period (the next solve replaces it).
  BaselineLlc(const BaselineLlcGains& gains, const LlcVehicle& vehicle, double hold_s);

  bool setTrajectory(const TargetTrajectory& trajectory) override;
  ActuatorCommand step(double t_s, const VehicleState& estimate) override;
  void reset() override;
  const LlcDiagnostics& diagnostics() const override { return diagnostics_; }

 private:
  BaselineLlcGains gains_;
  LlcVehicle vehicle_;
  double hold_s_;
  TargetSampler sampler_;   ///< validates a trajectory, reads it once, and gives the fallback
  LlcTargets held_;         ///< the command held until the next trajectory
  double trajectory_end_s_ = -1e300;
  NormalLoadEstimator loads_;
  TorqueAllocator allocator_;
  ControlClock clock_;
  LlcDiagnostics diagnostics_;
};

}  // namespace codrive::control
