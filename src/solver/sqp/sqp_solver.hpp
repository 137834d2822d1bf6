#pragma once
// Real-time SQP for a non-periodic OcpNlp whose first state is fixed by equal bounds (the MPC
// case). Each iteration linearises dynamics and path constraints (exact Jacobians from the
// problem), builds a convex QP in the deviations and solves it with the Riccati interior-point
// solver. One iteration per call is the real-time iteration (as acados' SQP-RTI); more are run
// while the step is large and time remains.
//
// Hessian: the exact Hessian of the stage cost plus the path constraints' curvature weighted by
// the multipliers of the previous QP (the dynamics' curvature is left out: it costs most to
// differentiate twice and matters least), projected per stage onto the matrices whose
// eigenvalues are at least `hessian_floor` (inputs entering separably, as MPC-Curv's: the floor
// is added to their curvature, so the cost's own R is kept). Without the constraint curvature the iteration is a
// sequential *linear* program along the friction ellipse, and its steps jump between vertices;
// the floor is a proximal term that keeps each real-time step near the shifted warm start.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "core/worker_pool.hpp"
#include "solver/nlp/ocp_nlp.hpp"
#include "solver/qp/ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver {

struct SqpSettings {
  int max_iterations = 1;          ///< 1 = real-time iteration
  /// Budget of one solve on qp.clock: no iteration starts after it, and each QP gets what is
  /// left of it as its deadline, so a solve returns within the budget (plus one linearisation).
  double time_limit_s = 0.010;
  double step_tolerance = 1e-6;    ///< stop when the largest scaled step is below this
  bool constraint_curvature = true; ///< add lam^T d2g (else the cost Hessian only)
  double hessian_floor = 0.1;      ///< smallest eigenvalue kept in the convexified Hessian (scaled units)
  /// Threads that share the linearisation's stages (the caller counts; fixed at construction).
  /// Each stage's QP data are the same whichever thread computes them.
  int linearization_threads = 1;
  QpSettings qp{};
};

/// Converged: the step fell below step_tolerance. IterationLimit: max_iterations ran (the
/// real-time iteration's normal end). Deadline: the budget ran out after at least one full
/// iteration, whose point is returned. The others took no step: the first QP stopped at its
/// iteration limit (QpIterationLimit) or its deadline (QpDeadline), found the linearised hard
/// constraints infeasible (Infeasible), or failed numerically (QpFailure); NonFinite: the start
/// or a step was not finite.
enum class SqpStatus { Converged, IterationLimit, Deadline, QpIterationLimit, QpDeadline, Infeasible, QpFailure, NonFinite };
constexpr int kSqpStatusCount = 8;
const char* toString(SqpStatus s);
/// Converged, IterationLimit and Deadline return a new point; the others leave no usable one.
bool succeeded(SqpStatus s);

struct SqpStats {
  SqpStatus status = SqpStatus::NonFinite;
  QpStatus qp_status = QpStatus::NumericalFailure;
  int iterations = 0;
  int qp_iterations = 0;
  double step_norm = 0.0;           ///< largest scaled step of the last iteration
  /// Largest path-constraint or bound violation the step leaves, to first order: the last QP's
  /// largest soft slack (its hard sides hold in the linearisation); slacks within the QP's
  /// inequality tolerance count as none
  double max_violation = 0.0;
  int violated_stage = -1;          ///< where it is (-1 none)
  int violated_row = -1;            ///< path-constraint row, or -2 - i for bound i of z
  double solve_time_s = 0.0;
  double linearization_time_s = 0.0;
  double qp_time_s = 0.0;
};

class SqpSolver {
 public:
  /// Sizes are taken from `shape` (stages, nx, nu, ng) and fixed.
  explicit SqpSolver(const OcpNlp& shape, const SqpSettings& settings = {});

  /// Improves the trajectory (z_0..z_{N-1}, x_N) in place. The first state z_0[0:nx] must be
  /// fixed by equal bounds (the measured state). Never throws.
  SqpStatus solve(const OcpNlp& problem, std::vector<Eigen::VectorXd>& z, Eigen::VectorXd& x_terminal);
  const SqpStats& stats() const { return stats_; }
  /// Moves the QP's multipliers and slacks (the warm start of the next QP when settings.qp.warm_start)
  /// and the constraint-curvature multipliers by `stages` (>= 0, fractional: interpolated), as
  /// the caller shifted its trajectory; the last stages hold the previous horizon's end.
  void shiftDuals(double stages);
  /// Forgets the multipliers (a trajectory that does not continue the previous one).
  void resetDuals();
  SqpSettings& settings() { return settings_; }

 private:
  void linearize(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt);
  /// Sets the stats' violation from the QP solution whose step was just taken.
  void recordViolation();

  int N_, nx_, nu_, ng_;
  SqpSettings settings_;
  SqpStats stats_;
  OcpQp qp_;
  OcpQpSolution sol_;
  RiccatiQpSolver qp_solver_;
  /// Scratch of the linearisation of one stage.
  struct StageWorkspace {
    StageWorkspace(int nx, int nu, int ng)
        : zlo(nx + nu), zhi(nx + nu), glo(ng), ghi(ng), next(nx), g(ng), grad(nx + nu), lin(ng), quad(ng),
          jn(nx, nx + nu), jg(ng, nx + nu), hess(nx + nu, nx + nu), sym(nx + nu, nx + nu), eig(nx + nu),
          eig_x(nx) {}
    Eigen::VectorXd zlo, zhi, glo, ghi, next, g, grad, lin, quad;
    Eigen::MatrixXd jn, jg, hess, sym;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig, eig_x;
  };
  void linearizeStage(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt, int k,
                      StageWorkspace& w);
  std::vector<StageWorkspace> ws_;      ///< one per linearisation thread
  /// Scratch of the terminal stage's linearisation.
  struct TerminalWorkspace {
    explicit TerminalWorkspace(int nx) : xlo(nx), xhi(nx), lin(nx), quad(nx) {}
    Eigen::VectorXd xlo, xhi, lin, quad;
  };
  std::unique_ptr<core::WorkerPool> pool_;
  std::vector<Eigen::VectorXd> lam_g_;  ///< path-constraint multipliers of the last QP
  TerminalWorkspace terminal_ws_;
};

}  // namespace codrive::solver
