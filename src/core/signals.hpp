#pragma once
// Plain value types that flow between the layers (estimator -> planner -> LLC -> motors -> car).
// No layer reaches into another's internals; these are the only shared shapes.
#include <array>

namespace codrive {

/// Wheel order used everywhere: front-left, front-right, rear-left, rear-right.
enum WheelIndex : int { kFL = 0, kFR = 1, kRL = 2, kRR = 3 };
using WheelArray = std::array<double, 4>;

/// Vehicle state in the inertial frame with body-frame velocities (what an estimator reports).
struct VehicleState {
  double t_s = 0.0;         ///< time stamp
  double x_m = 0.0;         ///< position, inertial frame
  double y_m = 0.0;
  double psi_rad = 0.0;     ///< heading, 0 = +x, counter-clockwise positive
  double vx_mps = 0.0;      ///< body-frame longitudinal velocity of the centre of gravity
  double vy_mps = 0.0;      ///< body-frame lateral velocity (left positive)
  double r_radps = 0.0;     ///< yaw rate
  double ax_mps2 = 0.0;     ///< body-frame longitudinal acceleration (IMU)
  double ay_mps2 = 0.0;     ///< body-frame lateral acceleration (IMU)
  double delta_rad = 0.0;   ///< road-wheel steering angle (steering-shaft sensor)
  double ddelta_radps = 0.0;///< its rate
  WheelArray omega_radps{}; ///< wheel spin speeds
};

/// What the actuators are asked to do (LLC / motor controller -> car).
struct ActuatorCommand {
  WheelArray torque_nm{};        ///< drive (+) / regenerative (-) torque at each wheel
  double steering_rad = 0.0;     ///< requested road-wheel steering angle
  double brake_pressure_pa = 0.0;///< hydraulic brake request (0 in regen-only mode)
};

}  // namespace codrive

#include <vector>

namespace codrive {

/// The planner's predicted trajectory, the LLC's targets (MPC -> LLC). Samples are at absolute
/// times t_s (simulated time); all vectors have the same length.
struct TargetTrajectory {
  std::vector<double> t_s;          ///< sample times, strictly increasing
  std::vector<double> ax_mps2;      ///< longitudinal acceleration (body frame)
  std::vector<double> vx_mps;       ///< longitudinal velocity
  std::vector<double> r_radps;      ///< yaw rate
  std::vector<double> delta_rad;    ///< road-wheel steering angle
  std::vector<double> ddelta_radps; ///< steering rate
  std::vector<double> fm_n;         ///< planner's motor force per axle (baseline LLC uses it)
  std::vector<double> mtv_nm;       ///< planner's torque-vectoring moment
  bool empty() const { return t_s.empty(); }
  std::size_t size() const { return t_s.size(); }
};

}  // namespace codrive
