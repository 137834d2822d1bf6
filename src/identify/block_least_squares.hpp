#pragma once
// Levenberg-Marquardt for least squares whose residuals fall into blocks (the windows of a
// multiple-shooting fit): block w depends on the global parameters theta and on its own local
// parameters l_w only (a window's initial state, a sensor offset), so the normal equations are
// an arrow matrix. Each step eliminates the locals block by block (Schur complement), so a step
// costs O(blocks) and the few globals are solved densely:
//   S = A - sum_w B_w C_w^-1 B_w^T,   S dtheta = -(a - sum_w B_w C_w^-1 c_w),
//   dl_w = -C_w^-1 (c_w + B_w^T dtheta)
// with A, B_w, C_w the blocks of J^T J (Marquardt-damped on their diagonals) and a, c_w of J^T r.
// Jacobians are finite differences of the block residuals (forward while iterating, central for
// the covariance), computed in parallel over the blocks. A global pressed against its bound by
// the gradient is held there for the step; equal bounds hold a global fixed.
//
// The covariance of the globals is reported two ways, both at the solution:
//  - classic: sigma^2 S^-1 with sigma^2 = |r|^2 / (N - p), exact for independent residuals of
//    equal variance;
//  - per block (cluster-robust sandwich): S^-1 (G / (G - 1) sum_w g_w g_w^T) S^-1 with the
//    block's score g_w = J_wg^T r_w - B_w C_w^-1 J_wl^T r_w (its locals eliminated). It assumes
//    only that blocks are independent of each other, so residuals that are correlated or of
//    unequal size within a window (model mismatch, lagged or coloured sensor errors) widen it as
//    they should; it is the linearisation of a bootstrap over windows.
// Free of I/O and exceptions.
#include <Eigen/Core>
#include <vector>

#include "identify/levenberg_marquardt.hpp"

namespace codrive::identify {

class BlockResiduals {
 public:
  virtual ~BlockResiduals() = default;
  virtual int globals() const = 0;
  virtual int blocks() const = 0;
  virtual int locals(int block) const = 0;
  virtual int residuals(int block) const = 0;
  /// r_w(theta, l_w), already weighted; false when it is not finite.
  virtual bool evaluate(int block, const Eigen::VectorXd& theta, const Eigen::VectorXd& local,
                        Eigen::VectorXd& r) const = 0;
};

struct BlockLmSettings {
  int max_iterations = 100;
  double initial_damping = 1e-3;           ///< lambda relative to the diagonal of J^T J
  double relative_cost_tolerance = 1e-10;  ///< relative cost decrease below this: converged
  double relative_step_tolerance = 1e-9;   ///< |dtheta_i| <= tol (|theta_i| + tol) for all i
  int threads = 1;
};

struct BlockLmResult {
  LmStatus status = LmStatus::kNonFinite;
  Eigen::VectorXd theta;
  std::vector<Eigen::VectorXd> locals;
  double cost = 0.0;                   ///< 1/2 |r|^2
  int iterations = 0;
  int residuals = 0;
  int free_globals = 0;                ///< globals not held by equal bounds
  Eigen::MatrixXd covariance_classic;  ///< globals x globals; zero rows and columns for held ones
  Eigen::MatrixXd covariance_blocks;   ///< the per-block sandwich
  bool ok() const { return status == LmStatus::kConverged || status == LmStatus::kMaxIterations; }
};

BlockLmResult solveBlockLeastSquares(const BlockResiduals& f, const Eigen::VectorXd& theta0,
                                     const std::vector<Eigen::VectorXd>& locals0, const Eigen::VectorXd& lower,
                                     const Eigen::VectorXd& upper, const BlockLmSettings& settings = {});

}  // namespace codrive::identify
