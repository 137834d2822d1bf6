#pragma once
// A small Levenberg-Marquardt solver for nonlinear least squares min_theta 1/2 |r(theta)|^2,
// with Marquardt's scaling (the damping acts on diag(J^T J), so parameters of very different
// size, e.g. a tyre's B ~ 10 and a yaw inertia ~ 100 kg m^2, need no manual scaling), a box on
// the parameters (steps are projected onto it; a parameter pressed against its bound is held
// there for the iteration) and the covariance of the estimate at the end:
// sigma^2 (J^T J)^-1 with sigma^2 = |r|^2 / (N - p), the usual asymptotic covariance of a least-
// squares fit whose residuals are independent and of equal variance. Free of I/O and exceptions.
#include <Eigen/Core>
#include <functional>

namespace codrive::identify {

/// Residuals r(theta) and, when `jacobian` is not null, their Jacobian dr/dtheta (N x p).
using ResidualFunction =
    std::function<void(const Eigen::VectorXd& theta, Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian)>;

struct LmSettings {
  int max_iterations = 200;
  double initial_damping = 1e-3;        ///< lambda relative to diag(J^T J)
  double relative_step_tolerance = 1e-9;   ///< |dtheta| <= tol (|theta| + tol): converged
  double relative_cost_tolerance = 1e-12;  ///< relative cost decrease below this: converged
};

enum class LmStatus { kConverged, kMaxIterations, kNonFinite, kTooFewResiduals };
const char* toString(LmStatus s);

struct LmResult {
  LmStatus status = LmStatus::kNonFinite;
  Eigen::VectorXd theta;
  double cost = 0.0;              ///< 1/2 |r|^2 at theta
  int iterations = 0;
  int residuals = 0;              ///< N
  Eigen::MatrixXd covariance;     ///< sigma^2 (J^T J)^-1 (pseudo-inverse when singular)
  Eigen::VectorXd ci95_half;      ///< 1.96 sqrt(diag(covariance))
  bool ok() const { return status == LmStatus::kConverged || status == LmStatus::kMaxIterations; }
};

/// Minimises from theta0 within [lower, upper] (componentwise; use +-infinity for free, equal
/// bounds to hold a parameter fixed).
LmResult solveLevenbergMarquardt(const ResidualFunction& f, const Eigen::VectorXd& theta0,
                                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                 const LmSettings& settings = {});

/// The inverse of a symmetric positive semi-definite matrix through its eigen-decomposition;
/// directions without information (eigenvalues below 1e-14 of the largest) get none.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& a);

/// Central finite-difference Jacobian of f at theta (relative step 1e-6), for residuals
/// without an analytic derivative and for testing analytic ones.
Eigen::MatrixXd finiteDifferenceJacobian(const ResidualFunction& f, const Eigen::VectorXd& theta);

}  // namespace codrive::identify
