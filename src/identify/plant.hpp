#pragma once
// The vehicle the identification manoeuvres drive: the four-wheel simulator with its state
// estimator in the loop, or the planning model itself (to check that a fit recovers known
// parameters). Drivers see only this, and steer by what the car's computer has (measured()).
#include "core/signals.hpp"
#include "identify/log_sample.hpp"

namespace codrive::identify {

class Plant {
 public:
  virtual ~Plant() = default;
  /// Rolling straight at vx_mps, at rest otherwise, time 0.
  virtual void reset(double vx_mps) = 0;
  /// Advances by dt_s under the command (wheel torques, steering request).
  virtual void step(const ActuatorCommand& cmd, double dt_s) = 0;
  /// What the car's computer has now: the state estimate, t_s its stamp (fm_n, mtv_nm unset).
  virtual LogSample measured() const = 0;
  /// The plant's truth now, t_s the time (fm_n, mtv_nm of the torques at the wheels).
  virtual LogSample truth() const = 0;
  /// The plant's clock.
  virtual double time_s() const = 0;
  /// Limits the drivers respect.
  virtual double torqueMax_nm() const = 0;
  virtual double steeringMax_rad() const = 0;
  virtual double wheelRadius_m() const = 0;
  virtual double mass_kg() const = 0;
  /// How the commanded wheel torques become F_M and M_tv (measured wheel radius, track).
  virtual const TorqueConversion& conversion() const = 0;
};

}  // namespace codrive::identify
