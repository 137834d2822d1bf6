#pragma once
// Tuning of MPC-Curv (config/mpc.yaml; every key carries its unit).
#include <limits>
#include <string>

#include "core/settings_table.hpp"
#include "model/bicycle_model.hpp"
#include "model/cost.hpp"
#include "solver/sqp/sqp_solver.hpp"

namespace YAML {
class Node;
}

namespace codrive::planning {

/// The struct has no values of its own for what the file holds (NaN, 0): loadMpcSettings fills
/// it, so the command line and the tests run the same tuning.
struct MpcSettings {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  int horizon = 0;                  ///< T, stages
  double rate_hz = kUnset;          ///< controller update rate
  double time_scaling = kUnset;     ///< sigma: stage length = sigma / rate_hz
  int rk2_substeps = 0;             ///< RK2 steps per stage below rk2_substeps_below_mps
  /// A stage whose warm-start speed is below this integrates in rk2_substeps RK2 steps, one
  /// above: a single step of a stage is unstable for the lateral modes only at low speed.
  double rk2_substeps_below_mps = kUnset;
  /// The horizon ends within this band around the TRO line (soft): with the terminal speed it
  /// hands over to the TRO solution beyond the horizon, e.g. the set-up for a hairpin.
  double terminal_n_band_m = kUnset;
  model::CostWeights weights{};
  double soft_track_lin = kUnset;    ///< penalty per metre of track violation (scaled cost units)
  double soft_track_quad = kUnset;
  double soft_ellipse_lin = kUnset;  ///< per unit of friction-ellipse excess
  double soft_ellipse_quad = kUnset;
  double soft_terminal_lin = kUnset; ///< per (10 m/s) above the TRO speed at the horizon's end
  double soft_terminal_quad = kUnset;
  /// A path constraint the measured state already violates is relaxed to that violation at the
  /// first stage, fading to the real bound over this many stages (0: never relaxed). Without it
  /// the plant's own grip and slip (richer than the model's) read as an excess the plan must
  /// remove at once, and the plan brakes hard or stops rather than run on.
  int relax_stages = 0;        ///< grip rows (ellipses, power, slip, traction)
  int relax_track_stages = 0;  ///< track rows
  model::LowSpeedBlend low_speed{};
  int reinit_after_failures = 0;    ///< consecutive failures before re-initialising from TRO
  int sqp_iterations_low_speed = 0; ///< SQP iterations per tick below low_speed.v_dynamic_mps
  /// MPC tick -> its plan acts, as the stack counts on it (the baseline predicts its initial
  /// state over it); the plant's own delay is not the stack's to know.
  double computation_delay_s = kUnset;
  /// The real-time QP (solver::realTimeQpSettings) with the file's iterations, tolerances and
  /// budget.
  solver::SqpSettings sqp{};
  /// Set by the caller, not the file: the stack's torque vectoring and the run's speed limit.
  bool torque_vectoring = true;     ///< false: M_tv = 0 (the paper's baseline)
  double vmax_mps = 1e9;            ///< speed limit
  double stageTime_s() const { return time_scaling / rate_hz; }
};

/// Reads config/mpc.yaml (InputError naming file, line and key on bad input).
MpcSettings loadMpcSettings(const std::string& path);
/// The keys of config/mpc.yaml's sections horizon, cost, soft_constraints, low_speed, solver.
const core::SettingsTable<MpcSettings>& mpcSettingsTable();
/// The same from the file's parsed document (path names it in errors).
MpcSettings mpcSettingsFrom(const YAML::Node& doc, const std::string& path);

}  // namespace codrive::planning
