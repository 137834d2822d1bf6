#pragma once
// The surface's grip from the tyres' own curve, before the car reaches its limit. At the
// estimated state (v_x, v_y, r, delta) the planning model's tyres give a lateral acceleration;
// the IMU measures the one the car makes there. On a surface with less friction the same slip
// angles give less force, so the ratio measured over modelled falls with the friction, in any
// corner taken with some load, not only past the peak. The observer keeps exponentially
// forgotten sums over the ticks where the model's tyres carry a good share of their peak and the
// car does not brake or drive hard (combined slip, which the model's lateral curve does not
// hold, lowers the ratio there). Below a threshold (what the car the model was identified on
// stays above) the overall grip factor is threshold / ratio: the plans keep the same share of
// the car's own peak as the model's plans keep of the model's.
#include "model/vehicle_params.hpp"

namespace codrive::planning {

/// config/mpc.yaml, grip_observer.tyre:; the defaults are "off".
struct TyreGripSettings {
  bool enabled = false;
  double memory_s = 5.0;           ///< forgetting time of the sums
  double min_weight_s = 0.5;       ///< counted time before the factor moves
  double active_share_1 = 0.5;     ///< a tick counts where the model's a_y exceeds this share of its limit
  double max_long_share_1 = 0.3;   ///< and |a_x| stays below this share of it
  double min_speed_mps = 5.0;      ///< and v_x above this (the slip angles of a crawl are noise)
  double threshold_ratio_1 = 0.9;  ///< measured over modelled below this: the factor rises
  double max_factor_1 = 1.0;       ///< the planned grip shrinks at most to 1 / this
};

class TyreGripObserver {
 public:
  explicit TyreGripObserver(const TyreGripSettings& settings) : settings_(settings) {}
  /// One MPC tick dt_s after the last, at the estimated body velocities v_x, v_y [m/s], yaw rate
  /// r [rad/s] and road-wheel angle delta [rad], with the IMU's a_x, a_y [m/s^2]. Non-finite
  /// inputs are skipped.
  void update(const model::VehicleParams& model, double dt_s, double vx_mps, double vy_mps, double r_radps,
              double delta_rad, double ax_mps2, double ay_mps2);
  /// >= 1: divide the planned grip by it.
  double factor() const { return factor_; }
  /// measured over modelled lateral acceleration over the memory (NaN before any counted tick)
  double ratio() const;

 private:
  TyreGripSettings settings_;
  double measured_ = 0.0;   ///< forgotten sums of the counted ticks: measured a_y along the model's,
  double modelled_ = 0.0;   ///< the model's |a_y|,
  double weight_s_ = 0.0;   ///< and their time
  double factor_ = 1.0;
};

}  // namespace codrive::planning
