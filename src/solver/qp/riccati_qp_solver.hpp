#pragma once
// Primal-dual interior-point solver for OCP-QPs (Mehrotra predictor-corrector). Each Newton step
// eliminates the inequality multipliers, slacks and soft-constraint slacks stage by stage into
// diagonal terms of the stage Hessian and gradient, then solves the remaining LQ problem with one
// Riccati factorisation (shared by predictor and corrector), so an iteration costs
// O(N (nx + nu)^3). All workspaces are sized at construction; solve() does not allocate.
#include <chrono>
#include <vector>

#include <Eigen/Dense>

#include "solver/qp/ocp_qp.hpp"
#include "solver/qp/qp_settings.hpp"
#include "solver/qp/riccati_recursion.hpp"
#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {

class RiccatiQpSolver {
 public:
  /// Throws std::invalid_argument on inconsistent dimensions.
  explicit RiccatiQpSolver(const OcpQpDims& dims, const QpSettings& settings = {});

  /// Solves `qp`. With settings.warm_start, `sol` holds on entry the primal point (x, u) and
  /// dynamics multipliers to start from (e.g. the previous solution, shifted by the caller);
  /// slacks and inequality multipliers are re-centred from it. Never throws. On return `sol`
  /// holds the last iterate (after Deadline: the best one), except after NumericalFailure, when
  /// it is left as it was.
  QpStatus solve(const OcpQp& qp, OcpQpSolution& sol);

  const QpStats& stats() const { return stats_; }
  const QpSettings& settings() const { return settings_; }
  void setSettings(const QpSettings& settings) { settings_ = settings; }

 private:
  /// Inequality data and iterate of one stage. Rows are laid out as in OcpQp (u, x, general);
  /// every finite bound of a row is a side, and the sides are packed, hard ones first, then soft
  /// ones, so the interior-point loops run over the sides in play and branch on nothing.
  /// Side i: t = sign (g_row - d) + s >= 0 with multiplier lam; soft sides add s >= 0 with
  /// multiplier lam_s and the penalty z s + zq s^2 / 2.
  struct StageRows {
    int m = 0;                          ///< rows
    int n_hard = 0, n_sides = 0;        ///< sides [0, n_hard) are hard, [n_hard, n_sides) soft
    std::vector<int> row;               ///< row of each side
    std::vector<char> upper;            ///< the side is its row's upper bound
    Eigen::VectorXd sign;               ///< +1 lower bound, -1 upper bound
    Eigen::VectorXd d, z, zq;           ///< bound; soft penalties
    Eigen::VectorXd t, lam, s, lams;    ///< inequality slack and multiplier; soft slack and multiplier
    Eigen::VectorXd dt, dlam, ds, dlams;
    Eigen::VectorXd kept_dt, kept_dlam, kept_ds, kept_dlams, kept_dg;  ///< keepStep's copy
    Eigen::VectorXd rt, rs;             ///< inequality / soft stationarity residuals
    Eigen::VectorXd rc, rcs;            ///< complementarity right-hand sides
    Eigen::VectorXd invds;              ///< 1 / (soft slack Hessian after elimination)
    Eigen::VectorXd rhos;               ///< soft slack right-hand side
    Eigen::VectorXd rsl;                ///< soft stationarity residual of the step
    Eigen::VectorXd inv_t, a, inv_s;    ///< 1 / t, lam / t, 1 / s (soft): set once per iteration by
                                        ///< factorize(), read by the condensing, the step recovery
                                        ///< and the refinement
    Eigen::VectorXd g, dg, dgc;         ///< per row: values at the iterate (kept up to date by
                                        ///< takeStep: the rows are linear), of the step, of a
                                        ///< refinement correction
    Eigen::VectorXd weight, rho;        ///< per row: condensed weight and right-hand side
    Eigen::VectorXd lam_row;            ///< per row: sum of sign lam (and of sign dlam in refinement)
    Eigen::MatrixXd WC, WD;             ///< diag(weight_g) C, diag(weight_g) D
    bool has_d = true;                  ///< D != 0: the rows depend on the inputs (a
                                        ///< model's path rows often do not: all its
                                        ///< products are skipped)
  };

  /// Calls f(kernels::StageSizes<...>{}) with compile-time sizes when stage k has the MPC's
  /// (7 states, 3 inputs, 14 general rows, 7 states next), else with DynamicStage.
  template <class F>
  void forStage(int k, F&& f) const {
    if (dims_.nx[k] == 7 && dims_.nu[k] == 3 && dims_.ng[k] == 14 && (k == dims_.N || dims_.nx[k + 1] == 7))
      f(kernels::StageSizes<7, 3, 14>{});
    else f(kernels::DynamicStage{});
  }
  using Clock = std::chrono::steady_clock;
  /// Ends solve(): the status, its message and the statistics of the solve begun at `start`.
  QpStatus finish(QpStatus status, const char* message, Clock::time_point start);
  bool primalFeasible(const QpResiduals& r) const;
  bool converged(const QpResiduals& r) const;
  /// The residuals at iteration `it`, updated or (`fresh`) computed; false at a non-finite iterate.
  bool residualsAt(const OcpQp& qp, int it, bool& fresh);
  /// Counts the iterations in a row whose primal residuals did not halve (`stalled`).
  void trackPrimalProgress(const QpResiduals& res, double& primal_reference, int& stalled) const;
  /// Infeasible hard constraints: a Farkas ray, or primal residuals that stopped shrinking
  /// (tiny steps) while the multipliers blow up along a ray with a positive bound gap.
  bool hardConstraintsInfeasible(int stalled) const;
  /// Under a deadline, keeps the best iterate (largest scaled residual smallest) to return.
  void trackBestIterate(const OcpQp& qp, int it, const QpResiduals& res);
  /// The best iterate into `sol`, and its residuals and mu into the statistics.
  void writeBestIterate(const OcpQp& qp, OcpQpSolution& sol);
  /// Mehrotra's predictor-corrector step with the factorisation (one plain Newton step when no
  /// inequality is in play); returns the step length to take.
  double predictorCorrectorStep(const OcpQp& qp);
  bool checkData(const OcpQp& qp);
  bool loadRows(const OcpQp& qp);
  void initialize(const OcpQp& qp, const OcpQpSolution& sol);
  void evalRows(const OcpQp& qp, int k, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                Eigen::VectorXd& out) const;
  /// Residuals at the iterate; returns false when a residual is not finite.
  bool computeResiduals(const OcpQp& qp);
  /// What computeResiduals gathers over the stages: the residuals' inf-norms, the multiplier
  /// part of the stationarity (ray), the largest multiplier, the bound gap, the sum of products.
  struct ResidualNorms {
    double stat = 0.0, eq = 0.0, ineq = 0.0, comp = 0.0, ray = 0.0, mults = 0.0, gap = 0.0, mu_sum = 0.0;
  };
  /// Inequality and soft-side residuals of stage k, and its multipliers summed per row (lam_row).
  void sideResiduals(int k, ResidualNorms& n);
  /// Stationarity of stage k's x and u, and its multiplier part alone (the Farkas ray).
  template <class Z>
  void stationarityResiduals(const OcpQp& qp, int k, ResidualNorms& n);
  /// Defect of the dynamics from stage k to k + 1 (k < N).
  template <class Z>
  void dynamicsResiduals(const OcpQp& qp, int k, ResidualNorms& n);
  /// The same after a step alpha, from the last ones and without products with the data;
  /// returns false when they must be computed instead.
  bool updateResiduals(double alpha);
  bool infeasibilityCertified() const;
  bool factorize(const OcpQp& qp);
  /// Right-hand sides of the complementarity rows: lam t -> sigma_mu (affine: sigma_mu = 0),
  /// plus Mehrotra's second-order term from the predictor's step, or kept as they are.
  enum class Complementarity { kCentred, kMehrotra, kKept };
  /// Newton step for the current right-hand sides; `refine` allows iterative refinement.
  void computeStep(const OcpQp& qp, bool refine, double sigma_mu, Complementarity rhs);
  /// Gondzio's centrality correction: moves the complementarity right-hand sides so that after a
  /// step `alpha` every product lies within [0.1, 10] x target (pairs far off the central path
  /// otherwise block the step length while they alone converge).
  void addCentralityCorrection(double alpha, double target);
  /// Keeps the step aside (save) or takes the kept one back.
  void keepStep(bool save);
  /// Residual of the unreduced linearised KKT system at the step; returns its inf-norm.
  double linearizedResidual(const OcpQp& qp);
  /// Adds the correction that solves the linearised system for that residual.
  void refineStep(const OcpQp& qp);
  double maxStep() const;
  double complementarityAfter(double alpha) const;
  void takeStep(double alpha);
  /// The iterate, or with back = alpha the one before the last step alpha (iterate - alpha step).
  void writeSolution(const OcpQp& qp, OcpQpSolution& sol, double back = 0.0) const;

  OcpQpDims dims_;
  QpSettings settings_;
  QpStats stats_;
  RiccatiRecursion riccati_;

  std::vector<StageRows> rows_;
  std::vector<Eigen::VectorXd> x_, u_, pi_;      ///< primal iterate, dynamics multipliers
  std::vector<Eigen::VectorXd> dx_, du_, dpi_;   ///< Newton step
  std::vector<Eigen::VectorXd> kept_dx_, kept_du_, kept_dpi_;
  std::vector<Eigen::MatrixXd> Qt_, Rt_, St_;    ///< condensed stage Hessians
  std::vector<Eigen::VectorXd> qt_, rt_, bt_;    ///< condensed gradients, dynamics offsets
  std::vector<Eigen::VectorXd> rstat_x_, rstat_u_, rdyn_;
  std::vector<Eigen::VectorXd> ray_x_, ray_u_;   ///< multiplier terms of the stationarity
  std::vector<Eigen::VectorXd> lin_res_x_, lin_res_u_, lin_res_d_;  ///< step refinement
  std::vector<Eigen::VectorXd> cx_, cu_, cpi_;   ///< refinement corrections
  int pairs_ = 0;                                ///< complementarity pairs in play
  double mu_ = 0.0;
  double max_row_weight_ = 0.0;                  ///< largest condensed row weight of the factorisation
  double scale_stat_ = 1.0, scale_eq_ = 1.0, scale_ineq_ = 1.0;
  double ray_residual_ = 0.0, ray_gap_ = 0.0, multiplier_norm_ = 0.0;
  OcpQpSolution best_;                           ///< best iterate under a deadline, unless
  bool best_is_current_ = false;                 ///< it is the current one (not copied)
  double last_alpha_ = 0.0;                      ///< length of the step that made the iterate
  QpResiduals best_residuals_;
  double best_merit_ = 0.0, best_mu_ = 0.0;
};

}  // namespace codrive::solver
