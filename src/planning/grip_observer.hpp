#pragma once
// Online correction of the planning model's grip from what the car measures (its IMU), in two
// directions:
// - Overall: the friction ellipse's lambda is divided by a factor. Where the plan uses its grip
//   (planned or measured acceleration near the plan's own limit at the speed), the combined
//   acceleration the plan predicted, hypot(a_x, v_x r), is set against the one the IMU measured,
//   hypot(a_x, a_y). The IMU, not v_x r: the yaw-rate loop holds the measured yaw rate on the
//   plan's while a car with less grip slides wide, so |v_x r| matches the plan where a_y does not.
// - Braking: rho_long is scaled by a factor, from planned against measured deceleration.
// Each direction keeps exponentially forgotten sums over the ticks that count: planned against
// achieved is the car's shortfall. Short by more than a dead band (a lag or a bias is no grip),
// the factor becomes the one with which the model's plans (the plans times the factors they were
// made with) are what the car achieved; following its plans, the car earns grip back: the factor
// falls by a share per counted second, towards 1, so a plan probes the car's limit corner by
// corner. Never below 1 (grip the model does not have is not promised) nor above a bound.
// A cautious start (an aid of its own) starts the overall factor above 1, for a surface nothing
// is known of: the first corners are driven at a share of the model's grip, raised as the car
// shows that it follows.
#include <limits>
#include <string>

#include "core/settings_table.hpp"
#include "model/vehicle_params.hpp"
#include "planning/tyre_grip_observer.hpp"

namespace codrive::planning {

/// One direction's observer (config/mpc.yaml, grip_observer:); the defaults are "off".
struct GripObserverSettings {
  bool enabled = false;
  double active_share_1 = 0.8;   ///< a tick counts where planned or measured exceeds this share of the plan's limit
  double memory_s = 1.0;         ///< forgetting time of the sums
  double min_weight_s = 0.0;     ///< counted time before the factor moves
  double dead_band_1 = 0.05;     ///< the car short of its plan by more than this share: the factor rises
  double recovery_per_s = 0.0;   ///< the car following its plan: the factor falls by this share per counted second
  double max_factor_1 = 1.0;     ///< the planned force shrinks at most to 1 / this
  double start_factor_1 = 1.0;   ///< the factor before any evidence
};

/// Both directions, as MPC-Curv uses them.
struct GripCorrectionSettings {
  GripObserverSettings braking;   ///< scales rho_long (planned against measured deceleration)
  GripObserverSettings lateral;   ///< divides lambda (planned against measured combined acceleration)
  TyreGripSettings tyre;          ///< divides lambda too (the tyres' curve against the IMU's a_y)
  /// the cautious start: the share of the model's grip first planned with, and the overall
  /// factor it starts from (1 / the share)
  double cautious_start_share_1 = 1.0;
  double cautious_start_factor_1 = 1.0;
};

/// Reads the grip_observer: section of an MPC settings file (strict, like the others). Both
/// directions come enabled, the cautious start's factor apart: a stack switches them
/// (config/stacks.yaml aids).
GripCorrectionSettings loadGripObserverSettings(const std::string& path);
/// The same from the file's parsed document (path names it in errors).
GripCorrectionSettings gripObserverSettingsFrom(const YAML::Node& doc, const std::string& path);
/// The keys of the grip_observer: section; its memory_s, min_weight_s, active_share_1 and
/// recovery_per_s hold for both directions (the table fills the braking one's, the lateral copies them).
const core::SettingsTable<GripCorrectionSettings>& gripObserverSettingsTable();

/// The combined acceleration the model's friction ellipse allows at body speed vx_mps with the
/// vehicle's lambda: sum over the axles of lambda D F_N, over the mass [m/s^2].
double gripLimit_mps2(const model::VehicleParams& vehicle, double vx_mps);

/// The factor by which a direction's planned force capacity must shrink for the car to do it.
class GripObserver {
 public:
  explicit GripObserver(const GripObserverSettings& settings);
  /// One MPC tick dt_s after the last: the acceleration magnitude the plan in force predicted for
  /// the estimate's time, the one measured then, and the plan's own limit then (made with the
  /// factor in force). Non-finite inputs are skipped.
  /// plan_factor_1: the factor the plan in force was made with, where another observer's larger
  /// one was applied (NaN: this observer's own).
  void update(double dt_s, double planned_mps2, double measured_mps2, double plan_limit_mps2,
              double plan_factor_1 = std::numeric_limits<double>::quiet_NaN());
  /// >= 1: divide the planned force capacity in this direction by it.
  double factor() const { return factor_; }
  void reset();

 private:
  GripObserverSettings settings_;
  double planned_ = 0.0;        ///< forgotten sums of the counted ticks: planned as made,
  double planned_model_ = 0.0;  ///< planned in the model's terms (times the factor then),
  double achieved_ = 0.0;       ///< measured,
  double weight_s_ = 0.0;       ///< and their time
  double factor_ = 1.0;
};

}  // namespace codrive::planning
