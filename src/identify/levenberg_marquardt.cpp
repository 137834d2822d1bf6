#include "identify/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace codrive::identify {

const char* toString(LmStatus s) {
  switch (s) {
    case LmStatus::kConverged: return "converged";
    case LmStatus::kMaxIterations: return "max_iterations";
    case LmStatus::kNonFinite: return "non_finite";
    case LmStatus::kTooFewResiduals: return "too_few_residuals";
  }
  return "unknown";
}

Eigen::MatrixXd finiteDifferenceJacobian(const ResidualFunction& f, const Eigen::VectorXd& theta) {
  Eigen::VectorXd r0;
  f(theta, r0, nullptr);
  Eigen::MatrixXd J(r0.size(), theta.size());
  Eigen::VectorXd plus, minus;
  for (int i = 0; i < theta.size(); ++i) {
    const double h = 1e-6 * std::max(std::abs(theta(i)), 1e-3);
    Eigen::VectorXd t = theta;
    t(i) += h;
    f(t, plus, nullptr);
    t(i) = theta(i) - h;
    f(t, minus, nullptr);
    J.col(i) = (plus - minus) / (2.0 * h);
  }
  return J;
}

namespace {

Eigen::VectorXd project(Eigen::VectorXd t, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  return t.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

/// (J^T J)^-1 through its eigen-decomposition; directions without information get no variance
/// of their own but make the estimate's neighbours uncertain only as far as the data says.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& a) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
  const Eigen::VectorXd ev = es.eigenvalues();
  const double floor = 1e-14 * std::max(ev.maxCoeff(), 1e-300);
  Eigen::VectorXd inv = ev;
  for (int i = 0; i < ev.size(); ++i) inv(i) = ev(i) > floor ? 1.0 / ev(i) : 0.0;
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

LmResult solveLevenbergMarquardt(const ResidualFunction& f, const Eigen::VectorXd& theta0,
                                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                 const LmSettings& settings) {
  LmResult out;
  const int p = static_cast<int>(theta0.size());
  Eigen::VectorXd theta = project(theta0, lower, upper);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  f(theta, r, &J);
  out.residuals = static_cast<int>(r.size());
  out.theta = theta;
  if (r.size() <= p) {
    out.status = LmStatus::kTooFewResiduals;
    return out;
  }
  if (!r.allFinite() || !J.allFinite()) return out;
  double cost = 0.5 * r.squaredNorm();
  double lambda = settings.initial_damping;
  out.status = LmStatus::kMaxIterations;
  Eigen::VectorXd r_new;
  Eigen::MatrixXd J_new;
  for (int it = 0; it < settings.max_iterations; ++it) {
    out.iterations = it + 1;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    const Eigen::VectorXd scale = JtJ.diagonal().cwiseMax(1e-12 * std::max(JtJ.diagonal().maxCoeff(), 1e-300));
    // Parameters held at a bound by a gradient that points outward stay there this iteration
    // (projected steps alone would crawl along the bound).
    Eigen::VectorXd free_mask = Eigen::VectorXd::Ones(p);
    for (int i = 0; i < p; ++i)
      if ((theta(i) <= lower(i) && g(i) > 0.0) || (theta(i) >= upper(i) && g(i) < 0.0)) free_mask(i) = 0.0;
    bool improved = false;
    bool converged = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::MatrixXd A = free_mask.asDiagonal() * JtJ * free_mask.asDiagonal();
      A.diagonal() += lambda * scale;
      for (int i = 0; i < p; ++i)
        if (free_mask(i) == 0.0) A(i, i) = 1.0;
      const Eigen::VectorXd step = A.ldlt().solve(-free_mask.cwiseProduct(g));
      const Eigen::VectorXd candidate = project(theta + step, lower, upper);
      const Eigen::VectorXd moved = candidate - theta;
      if (!moved.allFinite()) break;
      if (moved.norm() <= settings.relative_step_tolerance * (theta.norm() + settings.relative_step_tolerance)) {
        converged = true;
        break;
      }
      f(candidate, r_new, &J_new);
      const double cost_new = r_new.allFinite() ? 0.5 * r_new.squaredNorm() : INFINITY;
      if (cost_new < cost && J_new.allFinite()) {
        const double decrease = (cost - cost_new) / std::max(cost, 1e-300);
        theta = candidate;
        r.swap(r_new);
        J.swap(J_new);
        cost = cost_new;
        lambda = std::max(lambda * 0.3, 1e-12);
        improved = true;
        if (decrease < settings.relative_cost_tolerance) converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (converged || !improved) {
      out.status = LmStatus::kConverged;
      break;
    }
  }
  out.theta = theta;
  out.cost = cost;
  for (int i = 0; i < p; ++i)
    if (lower(i) == upper(i)) J.col(i).setZero();  // a fixed parameter has no variance
  const double sigma2 = r.squaredNorm() / static_cast<double>(r.size() - p);
  out.covariance = sigma2 * pseudoInverse(J.transpose() * J);
  out.ci95_half = 1.96 * out.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  return out;
}

}  // namespace codrive::identify
