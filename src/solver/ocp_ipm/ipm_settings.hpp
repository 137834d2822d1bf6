#pragma once
// Settings, status and result of codrive's interior-point solver for stage-wise NLPs (OcpNlp).
// The defaults follow Ipopt's (Waechter & Biegler 2006) where the algorithm is the same.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/nlp/ocp_violation.hpp"

namespace codrive::solver {

struct OcpIpmSettings {
  double tolerance = 1e-8;             ///< scaled optimality error to stop at (Ipopt `tol`)
  /// Largest constraint violation at the optimum. Tighter than Ipopt's default: the dynamics
  /// defects of a lap whose open loop is unstable add up when its inputs are re-integrated, and
  /// the last Newton steps make them that small at the cost of an iteration or two.
  double constraint_tolerance = 1e-10;
  double acceptable_tolerance = 1e-6;  ///< "acceptable" after acceptable_iterations in a row
  int acceptable_iterations = 15;
  int max_iterations = 1000;
  double max_time_s = 120.0;
  double mu_init = 0.1;                ///< first barrier parameter
  double bound_push = 1e-2;            ///< initial point kept this far inside its bounds
  double bound_relax = 1e-8;           ///< bounds relaxed by this (relative) amount, as Ipopt
  int threads = 2;                     ///< derivative evaluation threads (1: nothing allocates per iteration)
  int print_level = 0;                 ///< 0 silent, 1 one line per iteration on stderr
};

enum class OcpIpmStatus {
  kOptimal,
  kAcceptable,
  kMaxIterations,
  kTimeLimit,
  kInfeasible,          ///< stuck at a point that clearly violates the constraints: no step reduces it
  kRestorationFailed,   ///< the line search found no acceptable step (there is no restoration phase)
  kNonFinite,           ///< the problem returned NaN or Inf
  kLinearSolverFailed,  ///< no Hessian regularisation gave the stage factorisation the right inertia
};

/// Name of a status, the words Ipopt's results use ("optimal", "max_iterations", ...).
const char* statusName(OcpIpmStatus s);

struct OcpIpmResult {
  OcpIpmStatus status = OcpIpmStatus::kLinearSolverFailed;
  bool optimal = false;  ///< kOptimal
  int iterations = 0;
  double objective = 0.0;
  double solve_time_s = 0.0;
  double max_constraint_violation = 0.0;
  using Violation = OcpViolation;
  Violation worst;  ///< where the largest violation is
  /// Where the time went: derivatives (Jacobians and Hessians), Newton steps (condensing,
  /// factorisation, solve), line search (trial evaluations).
  double derivatives_s = 0.0, newton_step_s = 0.0, line_search_s = 0.0;
  double final_mu = 0.0;
  double final_error = 0.0;       ///< scaled optimality error at the last iterate
  std::vector<Eigen::VectorXd> z;  ///< N stage vectors [x_k; u_k]
  Eigen::VectorXd x_terminal;      ///< x_N (non-periodic problems)
};

}  // namespace codrive::solver
