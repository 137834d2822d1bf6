#pragma once
// Tuning of MPC-Curv (config/mpc.yaml; every key carries its unit).
#include <string>

#include "model/bicycle_model.hpp"
#include "model/cost.hpp"
#include "solver/sqp/sqp_solver.hpp"

namespace codrive::planning {

inline solver::SqpSettings defaultSqp();

struct MpcSettings {
  int horizon = 40;                 ///< T, stages
  double rate_hz = 40.0;            ///< controller update rate
  double time_scaling = 1.5;        ///< sigma: stage length = sigma / rate_hz
  int rk2_substeps = 2;             ///< RK2 steps per stage below rk2_substeps_below_mps
  /// A stage whose warm-start speed is below this integrates in rk2_substeps RK2 steps, one
  /// above: a single step of a stage is unstable for the lateral modes only at low speed.
  double rk2_substeps_below_mps = 8.0;
  /// The horizon ends within this band around the TRO line (soft): with the terminal speed it
  /// hands over to the TRO solution beyond the horizon, e.g. the set-up for a hairpin.
  double terminal_n_band_m = 0.3;
  model::CostWeights weights{1e-9, 0.05, 1e-8, 1.0, 0.5};
  double soft_track_lin = 100.0;    ///< penalty per metre of track violation (scaled cost units)
  double soft_track_quad = 1000.0;
  double soft_ellipse_lin = 100.0;  ///< per unit of friction-ellipse excess
  double soft_ellipse_quad = 1000.0;
  double soft_terminal_lin = 10.0;  ///< per (10 m/s) above the TRO speed at the horizon's end
  double soft_terminal_quad = 100.0;
  /// A path constraint the measured state already violates is relaxed to that violation at the
  /// first stage, fading to the real bound over this many stages (0: never relaxed). Without it
  /// the plant's own grip and slip (richer than the model's) read as an excess the plan must
  /// remove at once, and the plan brakes hard or stops rather than run on.
  int relax_stages = 0;        ///< grip rows (ellipses, power, slip, traction)
  int relax_track_stages = 0;  ///< track rows
  bool torque_vectoring = true;     ///< false: M_tv = 0 (the paper's baseline)
  double vmax_mps = 1e9;            ///< speed limit
  model::LowSpeedBlend low_speed{};
  int reinit_after_failures = 3;    ///< consecutive failures before re-initialising from TRO
  int sqp_iterations_low_speed = 3; ///< SQP iterations per tick below low_speed.v_dynamic_mps
  solver::SqpSettings sqp = defaultSqp();
  double stageTime_s() const { return time_scaling / rate_hz; }
};

/// Real-time QP settings (solver::realTimeQpSettings) under at most two SQP iterations.
inline solver::SqpSettings defaultSqp() {
  solver::SqpSettings s;
  s.max_iterations = 2;
  s.qp = solver::realTimeQpSettings();
  return s;
}

/// Reads config/mpc.yaml (InputError naming file, line and key on bad input).
MpcSettings loadMpcSettings(const std::string& path);

}  // namespace codrive::planning
