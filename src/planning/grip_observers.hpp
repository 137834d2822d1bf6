#pragma once
// MPC-Curv's grip observers together: braking (rho_long), overall from the IMU's combined
// acceleration and overall from the tyres' curve (lambda), fed once a tick with what the plan in
// force predicted for the estimate's time and what the car measured then.
#include <algorithm>

#include "core/signals.hpp"
#include "planning/grip_observer.hpp"

namespace codrive::planning {

class GripObservers {
 public:
  explicit GripObservers(const GripCorrectionSettings& settings)
      : braking_(settings.braking), lateral_(settings.lateral), tyre_(settings.tyre) {}

  /// What the car's estimate measured at its stamp.
  struct Measured {
    double vx_mps = 0.0, vy_mps = 0.0, r_radps = 0.0, delta_rad = 0.0;
    double ax_mps2 = 0.0, ay_mps2 = 0.0;  ///< the IMU's
  };
  /// One tick dt_s after the last: planned, the targets of the plan in force; t_s, the
  /// estimate's stamp.
  void update(const model::VehicleParams& vehicle, double dt_s, const TargetTrajectory& planned, double t_s,
              const Measured& measured);

  /// >= 1: scale rho_long by it.
  double braking() const { return braking_.factor(); }
  /// >= 1: divide lambda by it; the larger of the two overall observers'.
  double overall() const { return std::max(lateral_.factor(), tyre_.factor()); }

 private:
  GripObserver braking_;
  GripObserver lateral_;
  TyreGripObserver tyre_;
};

}  // namespace codrive::planning
