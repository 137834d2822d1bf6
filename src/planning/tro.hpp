#pragma once
// Offline trajectory optimisation (the paper's TRO, problem (6)): a periodic lap in the spatial
// domain, forward Euler with step ds, cost -s_dot + u^T R u + q_beta (beta_dyn - beta_kin)^2,
// track, friction-ellipse, power and box constraints; solved by codrive's interior-point solver
// (or Ipopt, the reference) using exact derivatives of the templated model.
#include <string>
#include <vector>

#include "model/constraints.hpp"
#include "model/cost.hpp"
#include "planning/path_samples.hpp"
#include "planning/tro_settings.hpp"

namespace codrive::planning {

struct TroResult {
  std::string status;           ///< the solver's status, as reported ("optimal", "max_iterations", ...)
  std::string solver;           ///< which solver ran ("codrive" or "ipopt")
  bool optimal = false;
  int iterations = 0;
  double solve_time_s = 0.0;
  double lap_time_s = 0.0;      ///< sum of ds / s_dot over the stages
  double centre_line_lap_time_s = 0.0;  ///< the speed profile on the centre line (initial guess)
  double max_constraint_violation = 0.0;
  /// Where that violation is, e.g. "track_left(+mu) by 0.31 at s = 63.5 m" ("" when feasible).
  std::string worst_violation;
  PathSamples path;
  std::vector<model::State> x;  ///< stage states (x_N = x_0)
  std::vector<model::Input> u;
  std::vector<double> t_s;      ///< time along the lap at each stage
  std::vector<int> substeps;    ///< forward-Euler substeps of each stage (troStageSubsteps)
};

TroResult solveTro(const model::VehicleParams& vehicle, const PathSamples& path, const TroSettings& settings);

/// The forward-Euler substeps of each stage (TroSettings::substeps_below_mps), from the speed of
/// the initial guess, at least the lap's lower speed bound: fixed for the whole solve, so the
/// NLP stays smooth. The centre-line profile is slower than the optimised line in the corners,
/// so it errs on the side of more substeps.
std::vector<int> troStageSubsteps(const std::vector<double>& guess_vx_mps, const TroSettings& settings);

/// Why a TRO is not optimal, for the user: the solver and its status, where the worst violation is, and
/// what to try when the solver ran out of time or iterations (a coarser grid).
std::string troFailureText(const TroResult& r);

/// Scales of the physical variables: the optimisers see z = x / scale (order one).
const model::State& stateScale();
const model::Input& inputScale();

}  // namespace codrive::planning
