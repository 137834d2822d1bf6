#pragma once
// Tuning of the TRO (config/tro.yaml; every key carries its unit). The struct has no values of
// its own for what the file holds: loadTroSettings fills it, so the command line and the tests
// optimise with the same settings.
#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"
#include "model/cost.hpp"
#include "solver/nlp/ipopt_ocp_solver.hpp"
#include "solver/ocp_ipm/ipm_settings.hpp"

namespace codrive::planning {

struct TroSettings {
  /// Set by the caller, not the file: the run's speed limit (--vmax), the stack's torque
  /// vectoring and the centre-line reference run.
  double vmax_mps = std::numeric_limits<double>::infinity();
  /// false: M_tv = 0, the line of a car without optimised torque vectoring (the paper's baseline)
  bool torque_vectoring = true;
  /// Hold the car on the centre line (|n| <= 1 cm): the reference "centre-line run" of the same
  /// car and model that the optimised line must beat.
  bool centre_line_only = false;

  // from the file
  double vx_min_mps = std::numeric_limits<double>::quiet_NaN();  ///< TRO stays in the dynamic model's range
  model::CostWeights weights{};  ///< R and q_beta (q_n is MPC-Curv's: 0 here)
  /// A stage whose guessed speed v is below this takes m = ceil((this / v)^2) forward-Euler
  /// substeps of ds / m (at most max_substeps), one above: the spatial step of the lateral modes
  /// shrinks as v^2, so a single step of ds is unstable for them at low speed (tro_accuracy).
  double substeps_below_mps = std::numeric_limits<double>::quiet_NaN();
  int max_substeps = 0;
  /// Start every stage in the model's quasi-steady trim (tro_initial_guess.hpp); false: the
  /// speed profile with zero lateral states.
  bool trim_initial_guess = true;
  /// "codrive": codrive's own interior-point solver (solver/ocp_ipm); "ipopt": the reference.
  std::string solver;
  /// With solver "codrive": Ipopt solves the problem again when the own solver ends anywhere but
  /// at the optimum (TroResult::solver then says "ipopt" and the status names both outcomes).
  bool ipopt_fallback = true;
  solver::OcpIpmSettings ocp_ipm{};
  solver::IpoptSettings ipopt{};
};

/// The TRO solvers by name ("codrive", "ipopt"); throws std::invalid_argument on another name.
void checkTroSolverName(const std::string& name);

/// Reads config/tro.yaml (InputError naming file, line and key on bad input).
TroSettings loadTroSettings(const std::string& path);
/// The same from the file already read (`path` names it in errors).
TroSettings troSettingsFrom(const YAML::Node& doc, const std::string& path);
/// The keys of config/tro.yaml.
const core::SettingsTable<TroSettings>& troSettingsTable();

}  // namespace codrive::planning
