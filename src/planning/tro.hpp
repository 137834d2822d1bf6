#pragma once
// Offline trajectory optimisation (the paper's TRO, problem (6)): a periodic lap in the spatial
// domain, forward Euler with step ds, cost -s_dot + u^T R u + q_beta (beta_dyn - beta_kin)^2,
// track, friction-ellipse, power and box constraints; solved by codrive's interior-point solver
// (or Ipopt, the reference) using exact derivatives of the templated model.
#include <limits>
#include <string>
#include <vector>

#include "model/constraints.hpp"
#include "model/cost.hpp"
#include "planning/path_samples.hpp"
#include "solver/nlp/ipopt_ocp_solver.hpp"
#include "solver/ocp_ipm/ipm_settings.hpp"

namespace codrive::planning {

struct TroSettings {
  double vmax_mps = std::numeric_limits<double>::infinity();  ///< optional speed limit
  double vx_min_mps = 3.0;  ///< TRO stays in the dynamic model's range
  /// Hold the car on the centre line (|n| <= 1 cm): the reference "centre-line run" of the same
  /// car and model that the optimised line must beat.
  bool centre_line_only = false;
  /// false: M_tv = 0, the line of a car without optimised torque vectoring (the paper's baseline)
  bool torque_vectoring = true;
  model::CostWeights weights{};
  /// Start every stage in the model's quasi-steady trim (tro_initial_guess.hpp); false: the
  /// speed profile with zero lateral states.
  bool trim_initial_guess = true;
  /// "codrive": codrive's own interior-point solver (solver/ocp_ipm); "ipopt": the reference.
  std::string solver = "codrive";
  /// With solver "codrive": Ipopt solves the problem again when the own solver ends anywhere but
  /// at the optimum (TroResult::solver then says "ipopt" and the status names both outcomes).
  bool ipopt_fallback = true;
  solver::OcpIpmSettings ocp_ipm{};
  solver::IpoptSettings ipopt{};
};

/// The TRO solvers by name ("codrive", "ipopt"); throws std::invalid_argument on another name.
void checkTroSolverName(const std::string& name);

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
};

TroResult solveTro(const model::VehicleParams& vehicle, const PathSamples& path, const TroSettings& settings = {});

/// Why a TRO is not optimal, for the user: the solver and its status, where the worst violation is, and
/// what to try when the solver ran out of time or iterations (a coarser grid).
std::string troFailureText(const TroResult& r);

/// Scales of the physical variables: the optimisers see z = x / scale (order one).
const model::State& stateScale();
const model::Input& inputScale();

}  // namespace codrive::planning
