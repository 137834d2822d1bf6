#pragma once
// The paper's ablation baseline (the LLC of its reference, vazquez2020): no state tracking.
//   r_target  = v delta_t / (L + K_us v^2)   (steady-state yaw rate of the steering target)
//   tau_z     = K_P (r_target - r)            (same allocator as the full LLC)
//   tau_total = 2 F_M R                       (MPC's drive force per axle, no a_x tracking)
//   delta_act = delta_t                       (no delay compensation)
#include "control/control_clock.hpp"
#include "control/llc_vehicle.hpp"
#include "control/low_level_controller.hpp"
#include "control/normal_load_estimator.hpp"
#include "control/target_sampler.hpp"
#include "control/torque_allocator.hpp"
#include "control/yaw_rate_controller.hpp"

namespace codrive::control {

/// Gains of the baseline (config/llc.yaml, section baseline:).
struct BaselineLlcGains {
  TargetSamplerParams sampler{0.0, 5.0, 1.0};  ///< no delay shift: that is an LLC adaptation
  YawRateControllerParams yaw;
  double understeer_gradient_rads2pm = 0.001;  ///< K_us in r = v delta / (L + K_us v^2)
  NormalLoadEstimatorParams loads;
};

/// Steady-state yaw rate of a car with understeer gradient K_us at speed v and steering delta.
double steadyStateYawRate_radps(double vx_mps, double delta_rad, double wheelbase_m,
                                double understeer_gradient_rads2pm);

class BaselineLlc final : public LowLevelController {
 public:
  BaselineLlc(const BaselineLlcGains& gains, const LlcVehicle& vehicle);

  bool setTrajectory(const TargetTrajectory& trajectory) override;
  ActuatorCommand step(double t_s, const VehicleState& estimate) override;
  void reset() override;
  const LlcDiagnostics& diagnostics() const override { return diagnostics_; }

 private:
  BaselineLlcGains gains_;
  LlcVehicle vehicle_;
  TargetSampler sampler_;
  NormalLoadEstimator loads_;
  TorqueAllocator allocator_;
  ControlClock clock_;
  LlcDiagnostics diagnostics_;
};

}  // namespace codrive::control
