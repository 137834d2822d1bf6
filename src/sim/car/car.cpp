#include "sim/car/car.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

Car::Car(const CarParams& params)
    : params_(params),
      tyre_(params.tyre),
      powertrain_(params.powertrain, params.brakes),
      steering_(params.steering),
      suspension_(params) {
  const ChassisParams& c = params_.chassis;
  const double xs[4] = {c.lf_m, c.lf_m, -c.lr_m, -c.lr_m};
  const double ys[4] = {0.5 * c.track_front_m, -0.5 * c.track_front_m, 0.5 * c.track_rear_m,
                        -0.5 * c.track_rear_m};
  for (int i = 0; i < 4; ++i) {
    wheel_x_m_[i] = xs[i];
    wheel_y_m_[i] = ys[i];
  }
  reset(0.0, 0.0, 0.0, 0.0);
}

SuspensionLoad Car::suspensionLoad(double vx_mps, double tyre_fx_sum_n,
                                   double tyre_fy_sum_n) const {
  SuspensionLoad load;
  load.tyre_fx_sum_n = tyre_fx_sum_n;
  load.tyre_fy_sum_n = tyre_fy_sum_n;
  load.drag_n = params_.aero.drag_coeff_ns2pm2 * vx_mps * std::abs(vx_mps);
  load.downforce_n = params_.aero.lift_coeff_ns2pm2 * vx_mps * vx_mps;
  return load;
}

WheelArray Car::steadyWheelLoads_n(double vx_mps, double tyre_fx_sum_n,
                                   double tyre_fy_sum_n) const {
  return suspension_.steadyWheelLoads_n(suspensionLoad(vx_mps, tyre_fx_sum_n, tyre_fy_sum_n));
}

void Car::reset(double x_m, double y_m, double psi_rad, double vx_mps) {
  state_ = CarState{};
  state_.x_m = x_m;
  state_.y_m = y_m;
  state_.psi_rad = psi_rad;
  state_.vx_mps = vx_mps;
  state_.omega_radps.fill(vx_mps / params_.wheels.radius_m);
  tyre_fx_sum_n_ = 0.0;
  tyre_fy_sum_n_ = 0.0;
  suspension_.reset(suspensionLoad(vx_mps, 0.0, 0.0));
  state_.fz_n = suspension_.wheelLoads_n(suspensionLoad(vx_mps, 0.0, 0.0));
  state_.pitch_rad = suspension_.pitch_rad();
  steering_.reset(0.0);
  powertrain_.reset();
  updateWheelAngles(0.0);
  time_s_ = 0.0;
  outputs_ = CarOutputs{};
  outputs_.fz_n = state_.fz_n;
  outputs_.wheel_ground_speed_mps.fill(vx_mps);
  outputs_.drag_n = params_.aero.drag_coeff_ns2pm2 * vx_mps * std::abs(vx_mps);
  outputs_.downforce_n = params_.aero.lift_coeff_ns2pm2 * vx_mps * vx_mps;
}

void Car::updateWheelAngles(double delta_rad) {
  // Ackermann: both front wheels point at the rear axle's turning centre; blended with parallel.
  const double wheelbase_m = params_.chassis.wheelbase_m();
  const double half_track_m = 0.5 * params_.chassis.track_front_m;
  double left = delta_rad;
  double right = delta_rad;
  if (std::abs(delta_rad) > 1e-12) {
    const double t = std::tan(delta_rad);
    const double sign = delta_rad > 0.0 ? 1.0 : -1.0;
    const double ack_left = sign * std::atan2(sign * wheelbase_m * t, wheelbase_m - half_track_m * t);
    const double ack_right = sign * std::atan2(sign * wheelbase_m * t, wheelbase_m + half_track_m * t);
    const double a = params_.steering.ackermann_1;
    left = delta_rad + a * (ack_left - delta_rad);
    right = delta_rad + a * (ack_right - delta_rad);
  }
  const double angles[4] = {left, right, 0.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    outputs_.wheel_angle_rad[i] = angles[i];
    cos_steer_[i] = std::cos(angles[i]);
    sin_steer_[i] = std::sin(angles[i]);
  }
}

void Car::holdSteering(bool hold) {
  if (hold != steering_held_) steering_.reset(steering_.angle_rad());  // the rack stops where it is
  steering_held_ = hold;
}

void Car::step(const ActuatorCommand& cmd, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  const double steer_request = std::isfinite(cmd.steering_rad) ? cmd.steering_rad : 0.0;
  if (!steering_held_) {
    steering_.step(steer_request, dt_s);
    state_.delta_rad = steering_.angle_rad();
    state_.ddelta_radps = steering_.rate_radps();
  } else {
    state_.ddelta_radps = 0.0;
  }
  updateWheelAngles(state_.delta_rad);

  powertrain_.step(cmd, state_.omega_radps, dt_s);
  state_.motor_torque_nm = powertrain_.motorTorque_nm();
  state_.brake_torque_nm = powertrain_.brakeTorque_nm();

  const int substeps = std::max(params_.integration.substeps_1, 1);
  const double h_s = dt_s / substeps;
  for (int k = 0; k < substeps; ++k) substep(h_s);
  time_s_ += dt_s;
}

Car::WheelSlip Car::wheelSlip(int i) const {
  const CarState& s = state_;
  const double radius_m = params_.wheels.radius_m;
  // Contact-patch velocity in the wheel frame.
  const double vwx = s.vx_mps - s.r_radps * wheel_y_m_[i];
  const double vwy = s.vy_mps + s.r_radps * wheel_x_m_[i];
  const double c = cos_steer_[i];
  const double sn = sin_steer_[i];
  WheelSlip slip;
  slip.v_long = c * vwx + sn * vwy;
  const double v_lat = -sn * vwx + c * vwy;
  slip.v_ref = std::max(std::abs(slip.v_long), params_.tyre.slip_speed_floor_mps);
  slip.kappa = (s.omega_radps[i] * radius_m - slip.v_long) / slip.v_ref;
  slip.alpha = std::atan(v_lat / slip.v_ref);
  return slip;
}

Car::WheelForce Car::wheelSubstep(int i, double h_s) {
  const double radius_m = params_.wheels.radius_m;
  const double inertia = params_.wheels.inertia_kgm2;
  const TyreParams& tp = params_.tyre;
  const double floor_mps = tp.slip_speed_floor_mps;
  const double rolling_nm = 0.25 * params_.aero.rolling_resistance_n * radius_m;
  CarState& s = state_;
  const WheelSlip slip = wheelSlip(i);
  const double v_long = slip.v_long, v_ref = slip.v_ref, kappa = slip.kappa, alpha = slip.alpha;
  const double omega = s.omega_radps[i];

  // Transient slip: exact first-order step over the distance rolled (plus the floor); at low
  // speed the force slip fades from the transient to the kinematic one.
  const double gain_kappa = transientSlipGain(v_long, floor_mps, tp.relaxation_length_long_m, h_s);
  const double gain_alpha = transientSlipGain(v_long, floor_mps, tp.relaxation_length_lat_m, h_s);
  const double kinematic_share = kinematicSlipShare(v_long, tp.relaxation_blend_speed_mps);
  double& kappa_t = s.slip_ratio_transient_1[i];
  double& alpha_t = s.slip_angle_transient_rad[i];
  alpha_t += gain_alpha * (alpha - alpha_t);
  const double kappa_t_pred = kappa_t + gain_kappa * (kappa - kappa_t);
  const double kappa_force = kappa_t_pred + kinematic_share * (kappa - kappa_t_pred);
  const double alpha_force = alpha_t + kinematic_share * (alpha - alpha_t);
  TyreForces tf = tyre_.forces(kappa_force, alpha_force, s.fz_n[i]);
  tf.fx_n *= friction_scale_;
  tf.fy_n *= friction_scale_;
  tf.dfx_dkappa_n *= friction_scale_;

  // Wheel spin, linearly implicit in F_x(omega) through the force slip:
  // I dw = h (T - R F_x(w_new)) - friction.
  const double dkappa_domega = (kinematic_share + (1.0 - kinematic_share) * gain_kappa) * radius_m / v_ref;
  const double dfx_domega = std::max(tf.dfx_dkappa_n, 0.0) * dkappa_domega;
  const double denom = inertia / h_s + radius_m * dfx_domega;
  const double omega_free = omega + (s.motor_torque_nm[i] - radius_m * tf.fx_n) / denom;
  const double stop = (s.brake_torque_nm[i] + rolling_nm) / denom;
  const double omega_new = std::abs(omega_free) <= stop ? 0.0 : omega_free - std::copysign(stop, omega_free);
  const double fx_cap = friction_scale_ * tyre_.loadScale(s.fz_n[i]) * s.fz_n[i] * tp.longitudinal.d_1;
  const double fx = std::clamp(tf.fx_n + dfx_domega * (omega_new - omega), -fx_cap, fx_cap);
  s.omega_radps[i] = omega_new;
  kappa_t = kappa_t_pred + gain_kappa * (omega_new - omega) * radius_m / v_ref;

  outputs_.slip_ratio_1[i] = kappa;
  outputs_.slip_angle_rad[i] = alpha;
  outputs_.fx_n[i] = fx;
  outputs_.fy_n[i] = tf.fy_n;
  outputs_.fz_n[i] = s.fz_n[i];
  outputs_.wheel_ground_speed_mps[i] = v_long;
  const double c = cos_steer_[i];
  const double sn = sin_steer_[i];
  return {c * fx - sn * tf.fy_n, sn * fx + c * tf.fy_n, s.motor_torque_nm[i] * omega_new};
}

void Car::integrateChassis(double fx_sum, double fy_sum, double mz_sum, double h_s) {
  CarState& s = state_;
  const ChassisParams& ch = params_.chassis;
  const double drag_n = params_.aero.drag_coeff_ns2pm2 * s.vx_mps * std::abs(s.vx_mps);
  const double ax = (fx_sum - drag_n) / ch.mass_kg;
  const double ay = fy_sum / ch.mass_kg;
  const double vx = s.vx_mps;
  const double vy = s.vy_mps;
  const double r = s.r_radps;
  s.vx_mps = vx + h_s * (ax + vy * r);
  s.vy_mps = vy + h_s * (ay - vx * r);
  s.r_radps = r + h_s * mz_sum / ch.yaw_inertia_kgm2;
  const double cpsi = std::cos(s.psi_rad);
  const double spsi = std::sin(s.psi_rad);
  s.x_m += h_s * (s.vx_mps * cpsi - s.vy_mps * spsi);
  s.y_m += h_s * (s.vx_mps * spsi + s.vy_mps * cpsi);
  s.psi_rad += h_s * s.r_radps;

  outputs_.ax_mps2 = ax;
  outputs_.ay_mps2 = ay;
  outputs_.drag_n = drag_n;
  outputs_.downforce_n = params_.aero.lift_coeff_ns2pm2 * vx * vx;
}

void Car::substep(double h_s) {
  CarState& s = state_;
  s.fz_n = suspension_.wheelLoads_n(suspensionLoad(s.vx_mps, tyre_fx_sum_n_, tyre_fy_sum_n_));

  double fx_sum = 0.0;
  double fy_sum = 0.0;
  double mz_sum = 0.0;
  double power_w = 0.0;
  for (int i = 0; i < 4; ++i) {
    const WheelForce f = wheelSubstep(i, h_s);
    fx_sum += f.fx_body_n;
    fy_sum += f.fy_body_n;
    mz_sum += wheel_x_m_[i] * f.fy_body_n - wheel_y_m_[i] * f.fx_body_n;
    power_w += f.power_w;
  }
  integrateChassis(fx_sum, fy_sum, mz_sum, h_s);

  tyre_fx_sum_n_ = fx_sum;
  tyre_fy_sum_n_ = fy_sum;
  suspension_.step(suspensionLoad(s.vx_mps, tyre_fx_sum_n_, tyre_fy_sum_n_), h_s);
  s.roll_rad = suspension_.roll_rad();
  s.roll_rate_radps = suspension_.rollRate_radps();
  s.pitch_rad = suspension_.pitch_rad();
  s.pitch_rate_radps = suspension_.pitchRate_radps();
  outputs_.drive_power_w = power_w;
}

VehicleState Car::truth() const {
  VehicleState v;
  v.t_s = time_s_;
  v.x_m = state_.x_m;
  v.y_m = state_.y_m;
  v.psi_rad = state_.psi_rad;
  v.vx_mps = state_.vx_mps;
  v.vy_mps = state_.vy_mps;
  v.r_radps = state_.r_radps;
  v.ax_mps2 = outputs_.ax_mps2;
  v.ay_mps2 = outputs_.ay_mps2;
  v.delta_rad = state_.delta_rad;
  v.ddelta_radps = state_.ddelta_radps;
  v.omega_radps = state_.omega_radps;
  return v;
}

double Car::kineticEnergy_j() const {
  const CarState& s = state_;
  double e = 0.5 * params_.chassis.mass_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps) +
             0.5 * params_.chassis.yaw_inertia_kgm2 * s.r_radps * s.r_radps;
  for (double w : s.omega_radps) e += 0.5 * params_.wheels.inertia_kgm2 * w * w;
  return e;
}

}  // namespace codrive::sim
