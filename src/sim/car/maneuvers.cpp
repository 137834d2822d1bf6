#include "sim/car/maneuvers.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "sim/car/car.hpp"
#include "sim/car/delay_line.hpp"
#include "sim/car/estimate_feed.hpp"

namespace codrive::sim {
namespace {

constexpr double kDt_s = 1e-3;
constexpr double kSpeed100kmh_mps = 100.0 / 3.6;

/// Drives a left-hand circle of radius R around (0, R) on the estimated state: path feedback
/// sets a curvature, a yaw-rate integrator on top of the kinematic steering absorbs the
/// understeer; PI on speed.
class CircleDriver {
 public:
  CircleDriver(const CarParams& p, double radius_m) : p_(p), radius_m_(radius_m) {}

  ActuatorCommand command(const VehicleState& s, double speed_ref_mps, double speed_ref_rate_mps2) {
    const double speed_mps = std::max(std::hypot(s.vx_mps, s.vy_mps), 1.0);
    const double dx = s.x_m;
    const double dy = s.y_m - radius_m_;
    const double error_m = std::hypot(dx, dy) - radius_m_;  // > 0 outside the circle
    const double tangent_rad = std::atan2(dy, dx) + 0.5 * core::kPi;
    const double course_rad = s.psi_rad + std::atan2(s.vy_mps, std::max(s.vx_mps, 0.1));
    const double heading_error_rad = core::wrapAngle(tangent_rad - course_rad);
    // Second-order error dynamics with omega_n = 1.5 rad/s, critically damped, at any speed.
    const double wn = 1.5;
    const double kappa = 1.0 / radius_m_ + (wn / speed_mps) * (wn / speed_mps) * error_m +
                         (2.0 * wn / speed_mps) * heading_error_rad;
    const double r_ref = speed_mps * kappa;
    const double limit = p_.steering.angle_max_rad;
    yaw_integral_rad_ = std::clamp(yaw_integral_rad_ + 0.4 * (r_ref - s.r_radps) * kDt_s,
                                   -limit, limit);
    ActuatorCommand cmd;
    cmd.steering_rad =
        std::clamp(std::atan(p_.chassis.wheelbase_m() * kappa) + yaw_integral_rad_, -limit, limit);

    // Speed: feed-forward of ramp and resistances, PI on the error.
    const double error_mps = speed_ref_mps - s.vx_mps;
    speed_integral_n_ = std::clamp(speed_integral_n_ + 400.0 * error_mps * kDt_s, -2000.0, 2000.0);
    const double force_n = p_.equivalentMass_kg() * (speed_ref_rate_mps2 + 2.0 * error_mps) +
                           p_.aero.drag_coeff_ns2pm2 * s.vx_mps * s.vx_mps +
                           p_.aero.rolling_resistance_n + speed_integral_n_;
    cmd.torque_nm.fill(0.25 * force_n * p_.wheels.radius_m);  // no yaw moment from the drive
    return cmd;
  }

  /// The true distance from the circle (the result's, not the driver's).
  double lateralError_m(const Car& car) const {
    const CarState& s = car.state();
    return std::hypot(s.x_m, s.y_m - radius_m_) - radius_m_;
  }

 private:
  const CarParams& p_;
  double radius_m_;
  double yaw_integral_rad_ = 0.0;
  double speed_integral_n_ = 0.0;
};

struct SkidpadRun {
  bool held = false;
  double end_speed_mps = 0.0;  ///< speed reference when the run ended
  SkidpadResult steady;
};

/// One run: settle at the start speed, ramp to target_mps (or until the circle is lost), hold.
SkidpadRun driveSkidpad(const CarParams& p, const SkidpadOptions& o, double target_mps,
                        double hold_s, const CarObserver& observe) {
  Car car(p);
  car.reset(0.0, 0.0, 0.0, o.speed_start_mps);
  EstimateFeed sensed(p, kManeuverSensorSeed, kDt_s);
  sensed.start(car);
  CircleDriver driver(p, o.radius_m);
  // The steering reaches the actuator after the same dead time as in the closed loop (the
  // steering link's delay); launch and coast-down do not steer and see their torques at once.
  DelayLine<double> steering_link(p.delays.steering_s, kDt_s, 0.0);
  SkidpadRun run;
  const double settle_s = 4.0;
  const double ramp_s = std::max(target_mps - o.speed_start_mps, 0.0) / o.speed_ramp_mps2;
  const double end_s = settle_s + ramp_s + hold_s;
  const double window_s = std::min(2.0, hold_s);
  double n = 0.0;
  SkidpadResult& r = run.steady;
  r.target_radius_m = o.radius_m;
  while (car.time() < end_s) {
    const double t = car.time();
    const bool ramping = t > settle_s && t < settle_s + ramp_s;
    const double speed_ref = std::min(
        o.speed_start_mps + o.speed_ramp_mps2 * std::max(t - settle_s, 0.0), target_mps);
    run.end_speed_mps = speed_ref;
    const VehicleState estimate = sensed.estimate();
    const ActuatorCommand sent = driver.command(estimate, speed_ref, ramping ? o.speed_ramp_mps2 : 0.0);
    ActuatorCommand cmd = sent;
    steering_link.push(t, sent.steering_rad);
    cmd.steering_rad = steering_link.output();
    car.step(cmd, kDt_s);
    sensed.update(car);
    if (observe) observe(car, estimate, sent);
    const double error_m = driver.lateralError_m(car);
    if (t > 2.0 && std::abs(error_m) > o.max_lateral_error_m) return run;  // circle lost
    if (car.time() > end_s - window_s) {
      const CarState& s = car.state();
      const CarOutputs& out = car.outputs();
      double fy_body_n = 0.0;
      for (int i = 0; i < 4; ++i)
        fy_body_n += std::sin(out.wheel_angle_rad[i]) * out.fx_n[i] +
                     std::cos(out.wheel_angle_rad[i]) * out.fy_n[i];
      const double speed = std::hypot(s.vx_mps, s.vy_mps);
      const double radius = std::hypot(s.x_m, s.y_m - o.radius_m);
      r.radius_m += radius;
      r.speed_mps += speed;
      r.steady_ay_mps2 += s.vx_mps * s.r_radps;
      r.path_ay_mps2 += speed * speed / radius;
      r.tyre_fy_over_mass_mps2 += fy_body_n / p.chassis.mass_kg;
      r.steering_rad += s.delta_rad;
      r.sideslip_rad += std::atan2(s.vy_mps, s.vx_mps);
      r.max_lateral_error_m = std::max(r.max_lateral_error_m, std::abs(error_m));
      n += 1.0;
    }
  }
  if (n > 0.0) {
    r.radius_m /= n;
    r.speed_mps /= n;
    r.steady_ay_mps2 /= n;
    r.path_ay_mps2 /= n;
    r.tyre_fy_over_mass_mps2 /= n;
    r.steering_rad /= n;
    r.sideslip_rad /= n;
  }
  run.held = true;
  return run;
}

}  // namespace

LaunchResult runLaunch(const CarParams& params, const TorqueFilter& traction_control,
                       double time_limit_s, const CarObserver& observe) {
  Car car(params);
  car.reset(0.0, 0.0, 0.0, 0.0);
  EstimateFeed sensed(params, kManeuverSensorSeed, kDt_s);
  sensed.start(car);
  LaunchResult result;
  result.traction_control = static_cast<bool>(traction_control);
  ActuatorCommand request;
  request.torque_nm.fill(params.powertrain.motor_torque_max_nm);
  while (car.time() < time_limit_s) {
    const VehicleState estimate = sensed.estimate();
    ActuatorCommand cmd = request;
    if (traction_control) cmd.torque_nm = traction_control(request.torque_nm, estimate, kDt_s);
    const double v_before = car.state().vx_mps;
    const double x_before = car.state().x_m;
    car.step(cmd, kDt_s);
    sensed.update(car);
    if (observe) observe(car, estimate, cmd);
    for (double k : car.outputs().slip_ratio_1) {
      result.max_slip_ratio_1 = std::max(result.max_slip_ratio_1, k);
      if (car.state().vx_mps > 5.0)
        result.max_slip_ratio_moving_1 = std::max(result.max_slip_ratio_moving_1, k);
    }
    result.max_ax_mps2 = std::max(result.max_ax_mps2, car.outputs().ax_mps2);
    const double v = car.state().vx_mps;
    if (v >= kSpeed100kmh_mps) {
      const double f = (kSpeed100kmh_mps - v_before) / (v - v_before);
      result.reached_100_kmh = true;
      result.time_0_100_kmh_s = car.time() - kDt_s * (1.0 - f);
      result.distance_m = x_before + f * (car.state().x_m - x_before);
      return result;
    }
  }
  result.time_0_100_kmh_s = car.time();
  result.distance_m = car.state().x_m;
  return result;
}

SkidpadResult runSkidpad(const CarParams& params, const SkidpadOptions& options,
                         const CarObserver& observe) {
  // Find where the quasi-static ramp loses the circle, then hold steady below it, stepping
  // down until a hold succeeds.
  const SkidpadRun ramp = driveSkidpad(params, options, 60.0, 0.0, observe);
  const double limit_mps = ramp.end_speed_mps;
  SkidpadResult best;
  for (double margin_mps = 0.2; margin_mps < 5.0; margin_mps += 0.2) {
    const SkidpadRun hold =
        driveSkidpad(params, options, limit_mps - margin_mps, options.hold_s, observe);
    if (hold.held) {
      best = hold.steady;
      break;
    }
  }
  best.target_radius_m = options.radius_m;
  best.limit_speed_mps = limit_mps;
  return best;
}

double expectedCoastdownDecel_mps2(const CarParams& params, double v_mps) {
  return (params.aero.drag_coeff_ns2pm2 * v_mps * v_mps + params.aero.rolling_resistance_n) /
         params.equivalentMass_kg();
}

CoastdownResult runCoastdown(const CarParams& params, double v0_mps, const CarObserver& observe) {
  Car car(params);
  car.reset(0.0, 0.0, 0.0, v0_mps + 1.0);
  EstimateFeed sensed(params, kManeuverSensorSeed, kDt_s);
  sensed.start(car);
  const ActuatorCommand idle;
  const double v_hi = v0_mps + 0.1;
  const double v_lo = v0_mps - 0.1;
  double t_hi = -1.0;
  double t_lo = -1.0;
  while (car.time() < 60.0 && t_lo < 0.0) {
    const double v_before = car.state().vx_mps;
    const VehicleState estimate = sensed.estimate();
    car.step(idle, kDt_s);
    sensed.update(car);
    if (observe) observe(car, estimate, idle);
    const double v = car.state().vx_mps;
    auto crossing = [&](double level) {
      return car.time() - kDt_s * (v - level) / (v - v_before);
    };
    if (t_hi < 0.0 && v <= v_hi) t_hi = crossing(v_hi);
    if (t_lo < 0.0 && v <= v_lo) t_lo = crossing(v_lo);
  }
  CoastdownResult r;
  r.v0_mps = v0_mps;
  r.decel_at_v0_mps2 = (t_lo > t_hi && t_hi >= 0.0) ? (v_hi - v_lo) / (t_lo - t_hi) : 0.0;
  r.expected_decel_mps2 = expectedCoastdownDecel_mps2(params, v0_mps);
  r.drag_at_v0_n = params.aero.drag_coeff_ns2pm2 * v0_mps * v0_mps;
  r.equivalent_mass_kg = params.equivalentMass_kg();
  return r;
}

}  // namespace codrive::sim
