#pragma once
// Wheel normal loads from the nominal data and the measured accelerations: static weight plus
// aero downforce (split like the weight, as in the planning model), longitudinal transfer
// m a_x h / L to the rear, lateral transfer m a_y h / t to the outer (right for a_y > 0) wheels,
// shared between the axles like the static load (no roll-stiffness data). The accelerations are
// low-pass filtered first because the IMU is noisy and the loads follow the chassis slowly.
#include "control/llc_vehicle.hpp"
#include "control/unset.hpp"

namespace codrive::control {

struct NormalLoadEstimatorParams {
  double accel_filter_time_s = kUnset;  ///< first-order filter on a_x, a_y (0 = unfiltered)
  double min_load_fraction_1 = kUnset;  ///< floor per wheel, fraction of its static load
};

/// Loads for given (already filtered) accelerations; order FL, FR, RL, RR.
WheelArray normalLoads_n(const LlcVehicle& vehicle, double vx_mps, double ax_mps2, double ay_mps2,
                         double min_load_fraction_1);

class NormalLoadEstimator {
 public:
  NormalLoadEstimator(const NormalLoadEstimatorParams& params, const LlcVehicle& vehicle);
  /// dt_s <= 0 (first tick) takes the measurement as is. Non-finite inputs keep the last value.
  const WheelArray& update(double vx_mps, double ax_mps2, double ay_mps2, double dt_s);
  const WheelArray& loads_n() const { return loads_n_; }
  void reset();

 private:
  NormalLoadEstimatorParams params_;
  LlcVehicle vehicle_;
  double ax_filtered_mps2_ = 0.0;
  double ay_filtered_mps2_ = 0.0;
  bool initialised_ = false;
  WheelArray loads_n_{};
};

}  // namespace codrive::control
