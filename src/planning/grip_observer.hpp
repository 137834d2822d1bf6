#pragma once
// Online correction of the planning model's grip, in two directions.
// - Braking: where the MPC plans braking near the friction limit, the car shows what it really
//   achieves. A car with less grip or downforce than the model (or a traction control that holds
//   the wheels below the peak) reaches only part of the planned a_x, arrives at the corner too
//   fast and runs wide. The friction ellipse's rho_long is scaled by planned / achieved.
// - Cornering: where the plan corners near the limit (|v_x r| planned or measured), a car whose
//   tyres give less side force than the model's understeers: its yaw rate stays below the plan's
//   although the steering follows it, and it runs wide at the apex. The ellipse's lambda is
//   divided by planned / achieved |v_x r|.
// Each direction keeps exponentially forgotten sums over the ticks where the plan or the car is
// near the limit, so one braking zone or corner is many samples and the car's lag behind the plan
// averages out over its ramps in and out. The plan is counted as it was made: in closed loop, where
// a plan at the limit asks 1 / factor of the model's force, the factor settles at the root of the
// model's grip over the car's, an under-correction that keeps it stable (counting the plan in the
// model's terms makes the factor neutrally stable, so every lag transient ratchets it up). A factor only ever reduces the planned force (>= 1):
// grip the model does not have is not promised, and a car better than its model loses nothing
// but some margin.

#include <string>

namespace codrive::planning {

/// One direction's observer (config/mpc.yaml, grip_observer:); the defaults are "off".
struct GripObserverSettings {
  bool enabled = false;
  double active_above_mps2 = 0.0;   ///< only ticks planning or measuring more than this
  double memory_s = 1.0;            ///< forgetting time of the sums
  double min_weight_s = 0.0;        ///< active time before the factor counts
  double max_factor_1 = 1.0;        ///< the planned force shrinks at most to 1 / this
};

/// Both directions, as the full stack's MPC uses them.
struct GripCorrectionSettings {
  GripObserverSettings braking;   ///< scales rho_long (planned against measured deceleration)
  GripObserverSettings lateral;   ///< scales lambda (planned against measured |v_x r|)
};

/// Reads the grip_observer: section of an MPC settings file (strict, like the others).
GripCorrectionSettings loadGripObserverSettings(const std::string& path);

/// The ratio of planned to achieved acceleration in one direction (magnitudes >= 0).
class GripObserver {
 public:
  explicit GripObserver(const GripObserverSettings& settings);
  /// One MPC tick dt_s after the last: the acceleration magnitude the plan in force predicted for
  /// the estimate's time, and the one measured then. Non-finite inputs are skipped.
  void update(double dt_s, double planned_mps2, double measured_mps2);
  /// >= 1: divide the planned force capacity in this direction by it.
  double factor() const { return factor_; }
  void reset();

 private:
  GripObserverSettings settings_;
  double planned_ = 0.0, achieved_ = 0.0, weight_s_ = 0.0;
  double factor_ = 1.0;
};

}  // namespace codrive::planning
