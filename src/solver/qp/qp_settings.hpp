#pragma once
// Settings, outcome and per-call statistics of the OCP-QP interior-point solver.
#include <limits>

#include "solver/qp/solve_clock.hpp"

namespace codrive::solver {

struct QpSettings {
  int max_iterations = 50;        ///< interior-point iterations per solve (30-40 typical worst)
  /// Deadline: checked before every iteration; once this much time on `clock` has passed since
  /// the solve started, it returns with status Deadline and the best iterate so far.
  double time_limit_s = std::numeric_limits<double>::infinity();
  SolveClock clock = SolveClock::ThreadCpu;
  // Termination (inf-norms). Each is relative to 1 + the size of the data it measures: gradients
  // for stationarity, b and x0 for equality, finite bounds for inequality.
  double tol_stationarity = 1e-8;
  double tol_equality = 1e-8;
  double tol_inequality = 1e-8;
  double tol_complementarity = 1e-10; ///< on every product multiplier * slack (absolute): a
                                      ///< spurious multiplier shifts the primal by ~ its size
  double mu0 = 1.0;               ///< initial barrier parameter: initial multiplier = mu0 / slack
  double min_initial_slack = 1e-1;///< slacks are at least this far from their bound at the start
  double fraction_to_boundary = 0.995;  ///< step stays this fraction inside the positive orthant
  int centrality_correctors = 0;  ///< Gondzio's correctors per iteration after Mehrotra's (each
                                  ///< one more solve with the same factorisation), tried only
  double centrality_below_step = 1.0;  ///< after a Mehrotra step shorter than this
  double regularization = 1e-12;  ///< always added to every pivot block of the Riccati recursion
  double max_regularization = 1e-4;///< raised (x100) up to this when a pivot block is not PD
  int refinement_steps = 3;       ///< iterative refinement of a step whose linearised KKT
  double refinement_tolerance = 1e-11;  ///< residual exceeds this (x stationarity scale)
  double refinement_min_weight = 1e8;   ///< refine only once some row weight lam / t exceeds
                                        ///< this: below, the condensed step is accurate
  double infinity = 1e20;         ///< bounds at or beyond this magnitude are inactive
  // Infeasibility: the multipliers grow along a ray certifying that no point meets the hard
  // constraints (Farkas). Declared when, relative to the multiplier size, the ray's residual is
  // below tol_infeasibility and its bound gap above sqrt(tol_infeasibility), or when primal
  // feasibility stalls for stall_iterations while the multipliers keep growing and, scaled to
  // unit size, are a ray to within stall_ray_tolerance.
  double tol_infeasibility = 1e-8;
  double min_infeasibility_multiplier = 1e3;
  int stall_iterations = 10;
  double stall_ray_tolerance = 1e-2;
  bool warm_start = false;        ///< start from the primal point held in the solution object
  double warm_start_mu0 = 1e-2;   ///< barrier parameter of a warm start (slack floor = its root)
};

/// Tolerances suited to a real-time loop (a tick's model error is far above 1e-6), one
/// refinement step, a start with fewer iterations on the MPC's QPs, and an infeasibility test that tolerates the large multipliers of heavily
/// penalised soft rows: the QPs of MPC-Curv's real-time iteration.
QpSettings realTimeQpSettings();

/// Solved: converged to the tolerances. MaxIterations, Deadline: stopped by a limit before that
/// (not a solution). Infeasible: the hard constraints cannot be met. NumericalFailure: bad data
/// or a factorisation that failed.
enum class QpStatus { Solved, MaxIterations, Infeasible, NumericalFailure, Deadline };

const char* toString(QpStatus status);

struct QpResiduals {  ///< inf-norms at the returned point
  double stationarity = 0.0;
  double equality = 0.0;
  double inequality = 0.0;
  double complementarity = 0.0;
};

struct QpStats {
  QpStatus status = QpStatus::NumericalFailure;
  int iterations = 0;
  QpResiduals residuals;
  double mu = 0.0;               ///< mean complementarity at the returned point
  double solve_time_s = 0.0;
  double riccati_time_s = 0.0;   ///< part of solve_time_s spent in factorisations and sweeps
  double regularization = 0.0;   ///< largest regularisation that was needed
  const char* message = "";      ///< why it stopped (static text)
};

}  // namespace codrive::solver
