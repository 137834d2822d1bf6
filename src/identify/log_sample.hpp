#pragma once
// What identification reads from a drive: one row per sample, in the planning model's terms.
// Every signal is what the car's computer has: the estimate's velocities, yaw rate, IMU
// accelerations and measured steering angle, at the estimate's own stamp t_s, and the motor
// force and yaw moment of the wheel torques it commanded (aligned to that stamp). The plant's
// truth, where a simulation knows it, is kept apart in DriveLog::truth for analysis and tests;
// the fit never reads it.
// The wheel torques of a log become the planning model's inputs here, in one place:
// F_M = sum of the four torques / (2 r) (the model's motor force acts on each axle) and
// M_tv = (right - left torques) (w / 2) / r (the yaw moment of a left/right difference).
#include <string>
#include <vector>

#include "core/signals.hpp"

namespace codrive::identify {

struct LogSample {
  double t_s = 0.0;          ///< the measurement's stamp (the estimate's t_est_s)
  double clock_s = 0.0;      ///< the computer's clock at the row: when fm_n, mtv_nm were commanded
  double vx_mps = 0.0;       ///< body frame at the CoG
  double vy_mps = 0.0;
  double r_radps = 0.0;
  double ax_mps2 = 0.0;      ///< body-frame specific force (IMU)
  double ay_mps2 = 0.0;
  double delta_rad = 0.0;    ///< road-wheel steering angle (measured)
  double fm_n = 0.0;         ///< motor force per axle, from the torques commanded at clock_s
  double mtv_nm = 0.0;       ///< torque-vectoring yaw moment, likewise
  int line = 0;              ///< line in the source file (0 for driven manoeuvres)
};

/// Which optional signals a log carries (v_x, r, delta and the drive are always there).
struct LogChannels {
  bool vy = true;   ///< lateral velocity estimate
  bool ay = true;   ///< lateral acceleration (IMU)
  bool ax = true;   ///< longitudinal acceleration (IMU)
};

/// One manoeuvre or one log file.
struct DriveLog {
  std::string name;               ///< manoeuvre name or file path
  std::vector<LogSample> rows;    ///< what the car recorded, in the order of its clock
  LogChannels channels;
  std::vector<LogSample> truth;   ///< the plant's truth at the same instants (simulation only; never fitted)
};

struct TorqueConversion {
  double wheel_radius_m = 0.231;
  double track_width_m = 1.2;
  double motorForce_n(const WheelArray& t) const { return (t[kFL] + t[kFR] + t[kRL] + t[kRR]) / (2.0 * wheel_radius_m); }
  double yawMoment_nm(const WheelArray& t) const {
    return (t[kFR] + t[kRR] - t[kFL] - t[kRL]) * 0.5 * track_width_m / wheel_radius_m;
  }
};

}  // namespace codrive::identify
