#pragma once
// The high-fidelity plant: a planar chassis (x, y, psi, v_x, v_y, r) on four wheels, each with
// its own spin dynamics and combined-slip tyre with relaxation lengths (transient slip), a sprung
// mass that rolls and pitches on the suspension (wheel loads, sim/car/suspension.hpp), aero drag
// and downforce, rolling resistance, the powertrain and the steering actuator. Full Ackermann
// (by default) on the front wheels. Commands act when step() receives them: the dead times
// before the actuators are the closed loop's link delays (sim::LinkDelays), not part of the car.
//
// Tyre transient: per wheel and direction, d(s')/dt = (|v_long| + v_floor) / sigma (s - s'),
// s the kinematic slip (ratio or angle), updated exactly over a step (exponential). Below the
// blend speed the force slip fades (cosine) from s' to s, the low-speed case: the steady model's
// slip-speed floor then damps the wheel and the car at a stop or a launch from rest.
//
// Integration (1 kHz calls, optional substeps): wheel loads from the suspension state and the
// previous substep's forces, chassis velocities explicit, wheel spin linearly implicit in the
// tyre's longitudinal slope through the transient slip (the stiff part at low speed), resisting
// torques (brakes, rolling resistance) as friction that stops a wheel but never reverses it, the
// pose with the new velocities, then roll and pitch (linearly implicit) under the new forces.
// Deterministic; step() never allocates or throws.
#include "core/signals.hpp"
#include "sim/car/car_params.hpp"
#include "sim/car/powertrain.hpp"
#include "sim/car/steering_actuator.hpp"
#include "sim/car/suspension.hpp"
#include "sim/car/tyre.hpp"

namespace codrive::sim {

/// The plant's true state.
struct CarState {
  double x_m = 0.0;
  double y_m = 0.0;
  double psi_rad = 0.0;
  double vx_mps = 0.0;              ///< body frame, at the CoG
  double vy_mps = 0.0;
  double r_radps = 0.0;
  WheelArray omega_radps{};
  double delta_rad = 0.0;           ///< road-wheel angle (bicycle equivalent, shaft sensor)
  double ddelta_radps = 0.0;
  WheelArray fz_n{};                ///< wheel loads (suspension)
  double roll_rad = 0.0;            ///< sprung mass, > 0: right side down (left turn)
  double roll_rate_radps = 0.0;
  double pitch_rad = 0.0;           ///< sprung mass, > 0: nose down (braking)
  double pitch_rate_radps = 0.0;
  WheelArray slip_ratio_transient_1{};   ///< relaxed slip ratio kappa'
  WheelArray slip_angle_transient_rad{}; ///< relaxed slip angle alpha'
  WheelArray motor_torque_nm{};     ///< applied motor torques
  WheelArray brake_torque_nm{};     ///< hydraulic brake torque magnitudes
};

/// Quantities derived in the last step (wheel frame forces, body-frame IMU accelerations).
struct CarOutputs {
  WheelArray slip_ratio_1{};        ///< kinematic (omega R - v_long) / v_ref
  WheelArray slip_angle_rad{};      ///< kinematic: direction of the contact patch's lateral velocity
  WheelArray fx_n{};                ///< tyre force along the wheel heading
  WheelArray fy_n{};                ///< tyre force across the wheel heading (left positive)
  WheelArray fz_n{};
  WheelArray wheel_angle_rad{};     ///< steer angle of each wheel (Ackermann)
  WheelArray wheel_ground_speed_mps{};  ///< wheel-centre speed along the wheel heading
  double ax_mps2 = 0.0;             ///< body-frame specific force (what an IMU measures)
  double ay_mps2 = 0.0;
  double drag_n = 0.0;
  double downforce_n = 0.0;
  double drive_power_w = 0.0;       ///< sum of motor torque times wheel speed
};

class Car {
 public:
  explicit Car(const CarParams& params);

  /// Places the car at rest or rolling straight at vx_mps (wheels rolling without slip, no
  /// transient slip, suspension settled under drag and downforce, actuators idle).
  void reset(double x_m, double y_m, double psi_rad, double vx_mps = 0.0);
  /// Advances by dt_s (nominally 1 ms). Non-finite commands count as zero; a non-positive or
  /// non-finite dt_s leaves the car unchanged.
  void step(const ActuatorCommand& cmd, double dt_s = 1e-3);

  const CarState& state() const { return state_; }
  const CarOutputs& outputs() const { return outputs_; }
  double time() const { return time_s_; }
  /// The true state as the estimator's value type (incl. IMU accelerations, steering, wheels).
  VehicleState truth() const;
  const CarParams& params() const { return params_; }
  const Tyre& tyre() const { return tyre_; }
  const Suspension& suspension() const { return suspension_; }

  /// Faults of the car at run time (tests of the safety layer; 1 and false after construction):
  /// every tyre force times scale, as the road's friction changes (a wet or dusty patch: the
  /// peak friction D of both directions scales, the peak slips stay) ...
  void setFrictionScale(double scale) { friction_scale_ = scale; }
  /// ... and a steering actuator that holds its angle whatever it is asked (a stuck rack).
  /// Released, it moves on from that angle at rest.
  void holdSteering(bool hold);
  double frictionScale() const { return friction_scale_; }

  /// Kinetic energy of the chassis (translation and yaw) and the four wheels' spin.
  double kineticEnergy_j() const;
  /// Steady-state wheel loads (roll and pitch settled) for body speed vx and tyre force sums
  /// (body frame).
  WheelArray steadyWheelLoads_n(double vx_mps, double tyre_fx_sum_n, double tyre_fy_sum_n) const;

 private:
  void updateWheelAngles(double delta_rad);
  void substep(double h_s);
  /// Wheel i's contact patch at the current state: its speed along the wheel, the slip's
  /// reference speed, slip ratio and slip angle.
  struct WheelSlip {
    double v_long = 0.0, v_ref = 0.0, kappa = 0.0, alpha = 0.0;
  };
  WheelSlip wheelSlip(int i) const;
  /// Wheel i's tyre force on the body (body frame) and its motor's power.
  struct WheelForce {
    double fx_body_n = 0.0, fy_body_n = 0.0, power_w = 0.0;
  };
  /// Steps wheel i's transient slip and spin over h_s at the loads in state_.fz_n.
  WheelForce wheelSubstep(int i, double h_s);
  /// Steps the chassis velocities (explicit) and pose over h_s under the tyre force sums.
  void integrateChassis(double fx_sum, double fy_sum, double mz_sum, double h_s);

  CarParams params_;
  Tyre tyre_;
  Powertrain powertrain_;
  SteeringActuator steering_;
  Suspension suspension_;
  CarState state_;
  CarOutputs outputs_;
  double time_s_ = 0.0;
  double wheel_x_m_[4];
  double wheel_y_m_[4];
  double cos_steer_[4] = {1.0, 1.0, 1.0, 1.0};
  double sin_steer_[4] = {0.0, 0.0, 0.0, 0.0};
  /// What loads the suspension at body speed vx with these tyre force sums (aero from vx).
  SuspensionLoad suspensionLoad(double vx_mps, double tyre_fx_sum_n, double tyre_fy_sum_n) const;

  double friction_scale_ = 1.0;
  bool steering_held_ = false;
  double tyre_fx_sum_n_ = 0.0;  ///< body-frame sums of the tyre forces, drive the load transfer
  double tyre_fy_sum_n_ = 0.0;
};

}  // namespace codrive::sim
