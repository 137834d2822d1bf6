#pragma once
// Online correction of the planning model's longitudinal grip. Where the MPC plans braking or
// driving near the friction limit, the car shows what it really achieves: a car with less grip or
// downforce than the model (or a traction control that holds the wheels below the peak) reaches
// only part of the planned a_x, arrives at the corner too fast and runs wide. The observer
// compares, over the ticks where the plan or the car brakes near the limit, the planned with the
// measured deceleration (exponentially forgotten sums, so one braking zone is many samples and
// the car's lag behind the plan averages out over its ramps in and out) and returns the factor by which the
// planner's longitudinal force must shrink: the friction ellipse's rho_long is scaled by it.
// It only ever reduces the planned force (factor >= 1): grip the model does not have is not
// promised, and a car better than its model loses nothing but some margin.

#include <string>

namespace codrive::planning {

/// Set by config/mpc.yaml (grip_observer:); the defaults are "off".
struct GripObserverSettings {
  bool enabled = false;
  double active_above_mps2 = 0.0;   ///< only ticks planning or measuring braking above this
  double memory_s = 1.0;            ///< forgetting time of the sums
  double min_weight_s = 0.0;        ///< active time before the factor counts
  double max_factor_1 = 1.0;        ///< the planned force shrinks at most to 1 / this
};

/// Reads the grip_observer: section of an MPC settings file (strict, like the others).
GripObserverSettings loadGripObserverSettings(const std::string& path);

class GripObserver {
 public:
  explicit GripObserver(const GripObserverSettings& settings);
  /// One MPC tick dt_s after the last: the a_x the plan in force predicted for the estimate's
  /// time and the measured a_x then. Non-finite inputs are skipped.
  void update(double dt_s, double planned_ax_mps2, double measured_ax_mps2);
  /// >= 1: divide the planned longitudinal force capacity by this.
  double factor() const { return factor_; }
  void reset();

 private:
  GripObserverSettings settings_;
  double planned_ = 0.0, achieved_ = 0.0, weight_s_ = 0.0;
  double factor_ = 1.0;
};

}  // namespace codrive::planning
