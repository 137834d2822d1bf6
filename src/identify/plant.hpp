#pragma once
// The vehicle the identification manoeuvres drive: the four-wheel simulator, or the planning
// model itself (to check that a fit recovers known parameters). Drivers see only this.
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
  /// What a logger records now (applied torques already converted to F_M, M_tv).
  virtual LogSample sample() const = 0;
  /// Limits the drivers respect.
  virtual double torqueMax_nm() const = 0;
  virtual double steeringMax_rad() const = 0;
  virtual double wheelRadius_m() const = 0;
  virtual double mass_kg() const = 0;
};

}  // namespace codrive::identify
