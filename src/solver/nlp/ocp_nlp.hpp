#pragma once
// A stage-wise nonlinear optimal-control problem, the shape both TRO and MPC-Curv have:
//   min  sum_k l_k(z_k)                     z_k = [x_k; u_k], k = 0..N-1
//   s.t. x_{k+1} = F_k(z_k)                 (x_N = x_0 when periodic, else a free last state)
//        g_lo_k <= g_k(z_k) <= g_hi_k,  z_lo_k <= z_k <= z_hi_k,  x_lo_N <= x_N <= x_hi_N
// Variables are whatever the problem chooses (codrive's problems pass scaled variables so the
// solver sees numbers of order one). Derivatives come from the problem (automatic
// differentiation of the templated model).
#include <Eigen/Core>

namespace codrive::solver {

class OcpNlp {
 public:
  virtual ~OcpNlp() = default;
  virtual int stages() const = 0;  ///< N
  virtual int nx() const = 0;
  virtual int nu() const = 0;
  virtual int ng() const = 0;      ///< path constraints per stage
  virtual bool periodic() const = 0;
  int nz() const { return nx() + nu(); }

  virtual void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                           Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const = 0;
  /// Bounds on the last state x_N (only for non-periodic problems).
  virtual void terminalBounds(Eigen::Ref<Eigen::VectorXd> x_lo, Eigen::Ref<Eigen::VectorXd> x_hi) const {}
  virtual void initialGuess(int k, Eigen::Ref<Eigen::VectorXd> z) const = 0;
  virtual void initialTerminalGuess(Eigen::Ref<Eigen::VectorXd> x) const {}

  /// Values: stage cost, next state F_k(z), path constraints g_k(z).
  virtual void evalStage(int k, const Eigen::VectorXd& z, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                         Eigen::Ref<Eigen::VectorXd> g) const = 0;
  /// First derivatives: cost gradient, dF/dz (nx x nz), dg/dz (ng x nz).
  virtual void evalStageJacobian(int k, const Eigen::VectorXd& z, Eigen::Ref<Eigen::VectorXd> cost_grad,
                                 Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g) const = 0;
  /// Values and first derivatives together (a linearisation needs both): by default the two
  /// calls above; automatic differentiation gets both from one pass.
  virtual void evalStageLinearization(int k, const Eigen::VectorXd& z, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                                      Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> cost_grad,
                                      Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g) const {
    evalStage(k, z, cost, next, g);
    evalStageJacobian(k, z, cost_grad, jac_next, jac_g);
  }
  /// Hessian of  sigma l_k + lam_next^T F_k + lam_g^T g_k  with respect to z (nz x nz).
  virtual void evalStageHessian(int k, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lam_next,
                                const Eigen::VectorXd& lam_g, Eigen::Ref<Eigen::MatrixXd> hess) const = 0;
  /// Everything a Newton step needs at once: values, first derivatives and the Hessian of
  /// sigma l_k + lam_next^T F_k + lam_g^T g_k. By default the calls above; automatic
  /// differentiation gets all of them from one second-order pass.
  virtual void evalStageDerivatives(int k, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lam_next,
                                    const Eigen::VectorXd& lam_g, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                                    Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> cost_grad,
                                    Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g,
                                    Eigen::Ref<Eigen::MatrixXd> hess) const {
    evalStageLinearization(k, z, cost, next, g, cost_grad, jac_next, jac_g);
    evalStageHessian(k, z, sigma, lam_next, lam_g, hess);
  }
  /// Hessian of the stage cost alone (the SQP's default curvature). Problems with a cheap cost
  /// should override this; the default differentiates the whole stage.
  virtual void evalStageCostHessian(int k, const Eigen::VectorXd& z, Eigen::Ref<Eigen::MatrixXd> hess) const {
    evalStageHessian(k, z, 1.0, Eigen::VectorXd::Zero(nx()), Eigen::VectorXd::Zero(ng()), hess);
  }
  /// Hessian of the stage cost plus lam_g^T g_k (the path constraints' curvature, without the
  /// dynamics'): the SQP's curvature when multipliers are at hand.
  virtual void evalStageCurvature(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& lam_g,
                                  Eigen::Ref<Eigen::MatrixXd> hess) const {
    evalStageHessian(k, z, 1.0, Eigen::VectorXd::Zero(nx()), lam_g, hess);
  }
  /// Soft path constraints for the SQP: per row, linear and quadratic penalty on the violation
  /// (0, 0 = hard). Ipopt treats every row as hard.
  virtual void softPenalty(int k, Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const {
    lin.setZero();
    quad.setZero();
  }
  /// Soft penalties of the bounds on x_N (0, 0 = hard).
  virtual void terminalSoftPenalty(Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const {
    lin.setZero();
    quad.setZero();
  }
};

}  // namespace codrive::solver
