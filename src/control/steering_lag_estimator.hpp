#pragma once
// Online estimate of the steering lag: the time from the LLC's steering command to the angle the
// steering-shaft sensor measures. A real car's steering dead time (bus, the actuator's own
// controller) and servo response are known only roughly, and the full LLC's delay shift has to
// match them: a shift tuned for 20 ms of dead time turns the car in 30 ms late at 50 ms.
//
// A bank of candidate pure delays tau_j on a grid: each measured angle (at its measurement time t)
// is compared with the command issued at t - tau_j, and each candidate keeps the exponentially
// forgotten sum of its squared errors. The estimate is the best candidate, refined by a parabola
// through its neighbours. A pure delay fitted to a dead time plus a second-order servo lands near
// the dead time plus the servo's group delay, the lag the shift compensates. Until the command
// has moved enough for the candidates to differ (the worst one's error at least min_contrast
// times the best one's, and by more than the sensor's noise), the estimate is the configured lag.
#include <array>
#include <cstddef>

#include "control/unset.hpp"

namespace codrive::control {

/// Set by config/llc.yaml (full:, steering_lag_*); unset (NaN) values are refused.
struct SteeringLagEstimatorParams {
  double min_s = kUnset;             ///< candidate lags: min_s, min_s + step_s, ..., max_s
  double max_s = kUnset;
  double step_s = kUnset;
  double forgetting_time_s = kUnset; ///< memory of the error sums
  double min_contrast_1 = kUnset;    ///< (worst - best) / best error sum before the estimate counts
  double min_spread_rad = kUnset;    ///< and the RMS of that difference per sample at least this
                                     ///< (above the angle sensor's noise: a launch's tiny steering
                                     ///< moves tell the candidates apart by chance)
  double configured_s = kUnset;      ///< the lag until then
};

class SteeringLagEstimator {
 public:
  static constexpr std::size_t kMaxCandidates = 64;
  static constexpr std::size_t kHistory = 128;  ///< commands kept (0.64 s at 200 Hz)

  /// Throws InputError for a grid that is empty, not finite or larger than kMaxCandidates.
  explicit SteeringLagEstimator(const SteeringLagEstimatorParams& params);

  /// The steering command issued at t_s (held by the actuator until the next one).
  void recordCommand(double t_s, double delta_cmd_rad);
  /// A steering angle measured at t_meas_s. Measurements that are not newer than the last one,
  /// not finite, or older than the command history are ignored.
  void observe(double t_meas_s, double delta_rad);

  double lag_s() const { return lag_s_; }
  bool converged() const { return converged_; }
  void reset();

 private:
  /// The command in force at t_s; false when t_s is before the history.
  bool commandAt(double t_s, double& delta_cmd_rad) const;
  void updateEstimate();

  SteeringLagEstimatorParams params_;
  std::size_t candidates_ = 0;
  std::array<double, kMaxCandidates> cost_{};
  double weight_ = 0.0;  ///< forgotten count of the samples in cost_
  std::array<double, kHistory> cmd_t_s_{}, cmd_rad_{};
  std::size_t head_ = 0, count_ = 0;  ///< ring buffer: next slot, entries held
  double last_meas_t_s_;
  double lag_s_;
  bool converged_ = false;
};

}  // namespace codrive::control
