#pragma once
// MPC-Curv's optimal-control problem (the paper's problem (7)) as a stage-wise NLP: time domain,
// RK2 over stages of sigma / rate seconds, the path data kappa(s), N_L(s), N_R(s) evaluated
// outside at the progress predicted by the previous solution, cost -s_dot + q_n n^2 + u^T R u +
// q_beta (beta_dyn - beta_kin)^2, track / friction-ellipse / power rows (soft for the SQP), box
// constraints, and the terminal speed constraint v_x,T <= V_x(s_T) from TRO.
#include <vector>

#include "model/constraints.hpp"
#include "planning/mpc_settings.hpp"
#include "planning/ad_stage_nlp.hpp"

namespace codrive::planning {

class MpcProblem : public AdStageNlp<MpcProblem> {
 public:
  MpcProblem(const model::VehicleParams& vehicle, const MpcSettings& settings);

  // -- data set every tick --
  void setInitialState(const model::State& x0) {
    x0_ = x0;
    updateInitialExcess();
  }
  void setPath(int k, const model::PathPoint& pp) {
    path_[k] = pp;
    if (k == 0) updateInitialExcess();
  }
  /// RK2 steps of stage k (default: settings.rk2_substeps on every stage). Fixed while a tick
  /// is solved, so the dynamics stay one smooth function of z.
  void setSubsteps(int k, int substeps) { substeps_[k] = substeps; }
  int substeps(int k) const { return substeps_[k]; }
  void setTerminalSpeed(double v_mps) { v_terminal_ = v_mps; }
  void setTerminalWidths(double left_m, double right_m) { terminal_left_ = left_m, terminal_right_ = right_m; }
  /// The TRO line's offset at the horizon's end: x_N is kept within terminal_n_band_m of it.
  void setTerminalOffset(double n_ref_m) { terminal_n_ref_ = n_ref_m; }
  void setInitialGuess(const std::vector<Eigen::VectorXd>* z, const Eigen::VectorXd* xt) { guess_ = z, guess_terminal_ = xt; }

  double dt() const { return dt_; }
  const model::PathPoint& path(int k) const { return path_[k]; }
  const model::VehicleParams& vehicle() const { return p_; }
  /// The friction ellipse the plan may use (the grip observers' correction of the model's).
  void setGrip(double ellipse_lambda_1, double ellipse_rho_long_1) {
    p_.ellipse_lambda = ellipse_lambda_1;
    p_.ellipse_rho_long = ellipse_rho_long_1;
  }

  // -- OcpNlp --
  int stages() const override { return settings_.horizon; }
  bool periodic() const override { return false; }
  void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                   Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const override;
  void terminalBounds(Eigen::Ref<Eigen::VectorXd> x_lo, Eigen::Ref<Eigen::VectorXd> x_hi) const override;
  void initialGuess(int k, Eigen::Ref<Eigen::VectorXd> z) const override;
  void initialTerminalGuess(Eigen::Ref<Eigen::VectorXd> x) const override;
  void evalStageCurvature(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& lam_g,
                          Eigen::Ref<Eigen::MatrixXd> hess) const override;
  void softPenalty(int k, Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const override;
  void terminalSoftPenalty(Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const override;

  /// Physical <-> scaled variables (the solvers see z = [x / sx; u / su]); fixed sizes, so that
  /// a tick's conversions take no heap.
  static Eigen::Matrix<double, model::kNz, 1> scaleStage(const model::State& x, const model::Input& u);
  static model::State stateOf(const Eigen::VectorXd& z);
  static model::Input inputOf(const Eigen::VectorXd& z);
  static model::State scaleState(const model::State& x);

  template <class T>
  Eigen::Matrix<T, model::kNx + model::kNg, 1> stageFunctions(int k, const Eigen::Matrix<T, model::kNz, 1>& z) const;
  template <class T>
  T stageCost(int k, const Eigen::Matrix<T, model::kNz, 1>& z) const;

 private:
  /// How far x0 already violates each row (>= 0): the relaxed bounds of the first stages.
  void updateInitialExcess();

  model::VehicleParams p_;  // its own: the grip changes between ticks (setGrip)
  const MpcSettings& settings_;
  double dt_;
  model::Bounds bounds_;
  std::vector<model::PathPoint> path_;
  std::vector<int> substeps_;
  model::State x0_ = model::State::Zero();
  model::ConstraintsT<double> initial_excess_ = model::ConstraintsT<double>::Zero();
  double v_terminal_ = 1e9, terminal_left_ = 1e9, terminal_right_ = 1e9, terminal_n_ref_ = 0.0;
  const std::vector<Eigen::VectorXd>* guess_ = nullptr;
  const Eigen::VectorXd* guess_terminal_ = nullptr;
};

extern template class AdStageNlp<MpcProblem>;  // instantiated in mpc_problem.cpp

}  // namespace codrive::planning
