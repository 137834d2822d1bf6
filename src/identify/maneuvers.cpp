#include "identify/maneuvers.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace codrive::identify {
namespace {

constexpr double kDt_s = 1e-3;
constexpr double kTwoPi = 6.28318530717958647692;

/// PI speed hold on equal wheel torques (no yaw moment from the drive).
class SpeedHold {
 public:
  SpeedHold(const Plant& plant, double speed_mps) : plant_(plant), speed_mps_(speed_mps) {}
  WheelArray torques(double vx_mps) {
    const double m = plant_.mass_kg();
    const double error = speed_mps_ - vx_mps;
    integral_n_ = std::clamp(integral_n_ + 1.5 * m * error * kDt_s, -3000.0, 3000.0);
    const double force_n = 3.0 * m * error + integral_n_;
    const double t = std::clamp(0.25 * force_n * plant_.wheelRadius_m(), -plant_.torqueMax_nm(), plant_.torqueMax_nm());
    return {t, t, t, t};
  }

 private:
  const Plant& plant_;
  double speed_mps_;
  double integral_n_ = 0.0;
};

/// Runs `command(t, estimate)` every 1 ms until it returns false or duration_s; logs at 200 Hz
/// what the car's computer has (the estimate and the command it just sent), the truth apart.
DriveLog drive(Plant& plant, const std::string& name, double v0_mps, double duration_s, double log_rate_hz,
               const std::function<bool(double, const LogSample&, ActuatorCommand&)>& command) {
  const long log_every = std::max(1L, std::lround(1.0 / (log_rate_hz * kDt_s)));
  DriveLog log;
  log.name = name;
  plant.reset(v0_mps);
  const long steps = std::lround(duration_s / kDt_s);
  for (long k = 0; k < steps; ++k) {
    ActuatorCommand cmd;
    LogSample now = plant.measured();
    if (!command(k * kDt_s, now, cmd)) break;
    if (k % log_every == 0) {
      now.clock_s = plant.time_s();
      now.fm_n = plant.conversion().motorForce_n(cmd.torque_nm);
      now.mtv_nm = plant.conversion().yawMoment_nm(cmd.torque_nm);
      log.rows.push_back(now);
      log.truth.push_back(plant.truth());
    }
    plant.step(cmd, kDt_s);
  }
  return log;
}

/// The car has left its tyres' grip: large body slip or a speed lost to a spin.
bool saturatedBeyondUse(const LogSample& s, double speed_mps) {
  return std::abs(s.vy_mps) > 0.25 * std::max(s.vx_mps, 1.0) || s.vx_mps < 0.6 * speed_mps;
}

std::string speedName(const char* what, double speed_mps) {
  return std::string(what) + "_" + std::to_string(static_cast<int>(std::lround(speed_mps))) + "mps";
}

}  // namespace

DriveLog driveRampSteer(Plant& plant, double speed_mps, double log_rate_hz) {
  SpeedHold hold(plant, speed_mps);
  const double settle_s = 1.0;
  const double rate_radps = 0.04;  // slow: each sample close to steady state
  const double delta_end = 0.9 * plant.steeringMax_rad();
  const double duration_s = settle_s + delta_end / rate_radps;
  return drive(plant, speedName("ramp_steer", speed_mps), speed_mps, duration_s, log_rate_hz,
               [&](double t, const LogSample& s, ActuatorCommand& cmd) {
                 if (t > settle_s && saturatedBeyondUse(s, speed_mps)) return false;
                 cmd.steering_rad = rate_radps * std::max(t - settle_s, 0.0);
                 cmd.torque_nm = hold.torques(s.vx_mps);
                 return true;
               });
}

DriveLog driveYawMomentRampSteer(Plant& plant, double speed_mps, double log_rate_hz) {
  SpeedHold hold(plant, speed_mps);
  const double settle_s = 1.0;
  const double rate_radps = 0.04;
  const double moment_per_steer_nm_per_rad = 3000.0;  // the rear saturates before the front
  const double delta_end = 0.9 * plant.steeringMax_rad();
  const double duration_s = settle_s + delta_end / rate_radps;
  const TorqueConversion& c = plant.conversion();
  // a left/right difference d on both axles gives M_tv = 4 d (w / 2) / r
  const double torque_per_moment = c.wheel_radius_m / (2.0 * c.track_width_m);
  return drive(plant, speedName("yaw_moment_ramp_steer", speed_mps), speed_mps, duration_s, log_rate_hz,
               [&](double t, const LogSample& s, ActuatorCommand& cmd) {
                 if (t > settle_s && saturatedBeyondUse(s, speed_mps)) return false;
                 cmd.steering_rad = rate_radps * std::max(t - settle_s, 0.0);
                 const double d = torque_per_moment * moment_per_steer_nm_per_rad * cmd.steering_rad;
                 cmd.torque_nm = hold.torques(s.vx_mps);
                 cmd.torque_nm[kFL] -= d;
                 cmd.torque_nm[kRL] -= d;
                 cmd.torque_nm[kFR] += d;
                 cmd.torque_nm[kRR] += d;
                 return true;
               });
}

DriveLog driveSineSteer(Plant& plant, double speed_mps, double log_rate_hz) {
  SpeedHold hold(plant, speed_mps);
  const double duration_s = 8.0;
  const double f0_hz = 0.5, f1_hz = 2.5, amplitude_rad = 0.04;
  return drive(plant, speedName("sine_steer", speed_mps), speed_mps, duration_s, log_rate_hz,
               [&](double t, const LogSample& s, ActuatorCommand& cmd) {
                 // linear chirp: phase = 2 pi (f0 t + (f1 - f0) t^2 / (2 T))
                 const double phase = kTwoPi * (f0_hz * t + 0.5 * (f1_hz - f0_hz) * t * t / duration_s);
                 cmd.steering_rad = amplitude_rad * std::sin(phase);
                 cmd.torque_nm = hold.torques(s.vx_mps);
                 return true;
               });
}

DriveLog driveFullAcceleration(Plant& plant, double log_rate_hz) {
  const double t_max = plant.torqueMax_nm();
  return drive(plant, "full_acceleration", 3.0, 8.0, log_rate_hz, [&](double, const LogSample& s, ActuatorCommand& cmd) {
    cmd.torque_nm = {t_max, t_max, t_max, t_max};
    return s.vx_mps < 28.0;
  });
}

DriveLog driveCoastDown(Plant& plant, double log_rate_hz) {
  return drive(plant, "coast_down", 28.0, 30.0, log_rate_hz, [&](double, const LogSample& s, ActuatorCommand&) {
    return s.vx_mps > 5.0;
  });
}

DriveLog driveSlalom(Plant& plant, double speed_mps, double amplitude_rad, double f_hz, double log_rate_hz) {
  SpeedHold hold(plant, speed_mps);
  return drive(plant, speedName("slalom", speed_mps), speed_mps, 6.0, log_rate_hz,
               [&](double t, const LogSample& s, ActuatorCommand& cmd) {
                 const double ramp = std::min(t / 1.0, 1.0);  // amplitude fades in over 1 s
                 cmd.steering_rad = ramp * amplitude_rad * std::sin(kTwoPi * f_hz * t);
                 cmd.torque_nm = hold.torques(s.vx_mps);
                 return true;
               });
}

std::vector<DriveLog> driveFitManeuvers(Plant& plant, double log_rate_hz) {
  std::vector<DriveLog> logs;
  for (double v : {10.0, 14.0, 18.0, 22.0}) logs.push_back(driveRampSteer(plant, v, log_rate_hz));
  for (double v : {10.0, 14.0, 18.0}) logs.push_back(driveYawMomentRampSteer(plant, v, log_rate_hz));
  logs.push_back(driveSineSteer(plant, 14.0, log_rate_hz));
  logs.push_back(driveFullAcceleration(plant, log_rate_hz));
  logs.push_back(driveCoastDown(plant, log_rate_hz));
  return logs;
}

DriveLog driveValidationManeuver(Plant& plant, double log_rate_hz) {
  return driveSlalom(plant, 15.0, 0.15, 0.5, log_rate_hz);
}

}  // namespace codrive::identify
