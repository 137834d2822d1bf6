#include "control/normal_load_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace codrive::control {

WheelArray normalLoads_n(const LlcVehicle& v, double vx_mps, double ax_mps2, double ay_mps2,
                         double min_load_fraction_1) {
  const double wheelbase_m = v.wheelbase_m();
  const double front_share = v.lr_m / wheelbase_m;  // static share of the front axle
  const double rear_share = v.lf_m / wheelbase_m;
  const double weight_n = v.mass_kg * v.gravity_mps2;
  const double net_n = weight_n + v.lift_coeff_ns2pm2 * vx_mps * vx_mps;
  const double long_transfer_n = v.mass_kg * ax_mps2 * v.cog_height_m / wheelbase_m;
  const double lat_transfer_n = v.mass_kg * ay_mps2 * v.cog_height_m / v.track_width_m;

  const double front_axle_n = net_n * front_share - long_transfer_n;
  const double rear_axle_n = net_n * rear_share + long_transfer_n;
  WheelArray fz{};
  fz[kFL] = 0.5 * front_axle_n - front_share * lat_transfer_n;
  fz[kFR] = 0.5 * front_axle_n + front_share * lat_transfer_n;
  fz[kRL] = 0.5 * rear_axle_n - rear_share * lat_transfer_n;
  fz[kRR] = 0.5 * rear_axle_n + rear_share * lat_transfer_n;
  // A wheel cannot pull the car down; a small floor also keeps load-proportional splits defined.
  const double static_front_n = 0.5 * weight_n * front_share;
  const double static_rear_n = 0.5 * weight_n * rear_share;
  fz[kFL] = std::max(fz[kFL], min_load_fraction_1 * static_front_n);
  fz[kFR] = std::max(fz[kFR], min_load_fraction_1 * static_front_n);
  fz[kRL] = std::max(fz[kRL], min_load_fraction_1 * static_rear_n);
  fz[kRR] = std::max(fz[kRR], min_load_fraction_1 * static_rear_n);
  return fz;
}

NormalLoadEstimator::NormalLoadEstimator(const NormalLoadEstimatorParams& params,
                                         const LlcVehicle& vehicle)
    : params_(params), vehicle_(vehicle) {
  validateLlcVehicle(vehicle_);
  if (!std::isfinite(params.accel_filter_time_s) || params.accel_filter_time_s < 0.0 ||
      !std::isfinite(params.min_load_fraction_1) || params.min_load_fraction_1 <= 0.0 ||
      params.min_load_fraction_1 > 1.0) {
    throw InputError("", 0, "normal load estimator: bad filter time or load floor");
  }
  reset();
}

void NormalLoadEstimator::reset() {
  ax_filtered_mps2_ = 0.0;
  ay_filtered_mps2_ = 0.0;
  initialised_ = false;
  loads_n_ = normalLoads_n(vehicle_, 0.0, 0.0, 0.0, params_.min_load_fraction_1);
}

const WheelArray& NormalLoadEstimator::update(double vx_mps, double ax_mps2, double ay_mps2,
                                              double dt_s) {
  if (!std::isfinite(vx_mps) || !std::isfinite(ax_mps2) || !std::isfinite(ay_mps2)) {
    return loads_n_;
  }
  const double dt = (std::isfinite(dt_s) && dt_s > 0.0) ? dt_s : 0.0;
  if (!initialised_ || params_.accel_filter_time_s <= 0.0) {
    ax_filtered_mps2_ = ax_mps2;
    ay_filtered_mps2_ = ay_mps2;
    initialised_ = true;
  } else {
    const double alpha = dt / (params_.accel_filter_time_s + dt);
    ax_filtered_mps2_ += alpha * (ax_mps2 - ax_filtered_mps2_);
    ay_filtered_mps2_ += alpha * (ay_mps2 - ay_filtered_mps2_);
  }
  loads_n_ = normalLoads_n(vehicle_, vx_mps, ax_filtered_mps2_, ay_filtered_mps2_,
                           params_.min_load_fraction_1);
  return loads_n_;
}

}  // namespace codrive::control
