#pragma once
// MPC-Curv, the online planner: follows the TRO racing line, solved by codrive's real-time SQP
// every tick, warm-started by shifting the previous solution (interpolated, since a stage lasts
// sigma ticks). Its curvilinear frame is the track's centre line, the frame TRO solved in: there
// the heading-dependent track constraint (3) is exact (the edges run parallel to the frame), and
// the path cost q_n (n - n_TRO(s))^2 keeps the car on the TRO line.
#include <memory>
#include <string>
#include <vector>

#include "core/signals.hpp"
#include "planning/mpc_problem.hpp"
#include "planning/raceline.hpp"
#include "planning/periodic_profile.hpp"
#include "solver/sqp/sqp_solver.hpp"

namespace codrive::planning {

/// The state MPC-Curv starts from: progress along the centre line and the reduced state
/// [n, mu, vx, vy, r, F_M, delta] relative to it.
struct MpcEstimate {
  double t_s = 0.0;
  double s_m = 0.0;
  model::State x = model::State::Zero();
};

struct MpcPlan {
  double t0_s = 0.0;               ///< time of the first stage
  double dt_s = 0.0;               ///< stage length
  std::vector<double> s_m;         ///< predicted progress, N + 1
  std::vector<model::State> x;     ///< predicted states, N + 1
  std::vector<model::Input> u;     ///< inputs, N
  bool ok = false;                 ///< this tick's solve succeeded
  bool fallback = false;           ///< the plan is the shifted previous one
  bool reinitialised = false;      ///< the warm start came from the TRO line
  solver::SqpStatus outcome = solver::SqpStatus::NonFinite;  ///< this tick's SQP outcome
  solver::QpStatus qp_status = solver::QpStatus::NumericalFailure;  ///< its last QP's outcome
  /// Worst constraint after the solve (to first order: the QP's largest soft slack,
  /// solver::SqpStats): its stage (-1 if none) and row (violationName names it).
  int violation_stage = -1;
  int violation_row = -1;
  double max_violation = 0.0;
  double solve_time_s = 0.0;
  int sqp_iterations = 0, qp_iterations = 0;
  int consecutive_failures = 0;
};

/// "sqp_outcome/qp_outcome", e.g. "iteration_limit/solved" (for messages; the plan holds enums
/// so that a tick builds no string).
std::string statusText(const MpcPlan& plan);
/// The plan's worst constraint, e.g. "track_left(+mu)" or "bound v_x" ("" if none).
std::string violationName(const MpcPlan& plan);

class MpcCurv {
 public:
  MpcCurv(const model::VehicleParams& vehicle, const MpcSettings& settings, const Raceline& line,
          std::shared_ptr<const track::ReferencePath> track);

  /// One controller tick. Never throws; a failed solve returns the shifted previous plan.
  const MpcPlan& step(const MpcEstimate& estimate);
  /// Forget the warm start: the next tick starts from the TRO line.
  void reset();
  /// Shrink the planned force capacity by factors >= 1, an online correction of the model's grip
  /// (GripObserver): the friction ellipse's rho_long times `braking_1`, its lambda divided by
  /// `lateral_1`.
  void setGripFactors(double braking_1, double lateral_1);
  /// The terminal speed for the line's v_line_mps with the grip factors in force (the line's own
  /// at the model's grip).
  double terminalSpeed_mps(double v_line_mps) const;

  const MpcPlan& plan() const { return plan_; }
  const track::ReferencePath& track() const { return *track_; }
  const PeriodicProfile& speedReference() const { return v_ref_; }
  const MpcSettings& settings() const { return settings_; }
  /// The problem as set up by the last step() (for the Ipopt reference and diagnostics).
  const MpcProblem& problem() const { return problem_; }
  const std::vector<Eigen::VectorXd>& warmStart() const { return z_; }
  const Eigen::VectorXd& warmStartTerminal() const { return xt_; }
  solver::SqpSolver& sqp() { return sqp_; }

  /// The LLC's targets from a plan (a_x, r, delta, delta_dot, ... at the stage times), written
  /// into `out` in place: with out's capacity from an earlier plan of the horizon, no allocation.
  static void targets(const model::VehicleParams& vehicle, const MpcSettings& settings, const MpcPlan& plan,
                      TargetTrajectory& out);
  static TargetTrajectory targets(const model::VehicleParams& vehicle, const MpcSettings& settings, const MpcPlan& plan);

 private:
  void initialiseFromLine(const MpcEstimate& e);
  void shiftWarmStart(double dt_shift_s, const MpcEstimate& e);
  void setPathData(const MpcEstimate& e);
  void writePlan(double t_s);

  model::VehicleParams vehicle_;
  double rho_long_nominal_1_ = 1.0;
  double lambda_nominal_1_ = 1.0;
  MpcSettings settings_;
  std::shared_ptr<const track::ReferencePath> track_;
  const Raceline& line_;
  PeriodicProfile v_ref_;  ///< TRO v_x(s)
  PeriodicProfile n_ref_;  ///< TRO n(s)
  MpcProblem problem_;
  solver::SqpSolver sqp_;
  std::vector<Eigen::VectorXd> z_, z_prev_;  ///< scaled stage variables, warm start / previous
  Eigen::VectorXd xt_, xt_prev_;
  std::vector<double> s_pred_;
  bool have_solution_ = false;
  bool rolling_ = false;  ///< has been above the dynamic speed since it was last slow
  double t_prev_ = 0.0;
  MpcPlan plan_;
};

}  // namespace codrive::planning
