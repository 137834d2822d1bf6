#include "planning/tro_initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "model/autodiff.hpp"
#include "model/bicycle_model.hpp"
#include "model/constraints.hpp"

namespace codrive::planning {

namespace X = model::X;
namespace U = model::U;

namespace {

model::State kinematicState(const model::VehicleParams& p, double v, double ax, double kappa) {
  const double delta = std::clamp(std::atan(p.wheelbase_m() * kappa), -p.delta_max_rad, p.delta_max_rad);
  model::State x;
  x << 0.0, 0.0, v, v * std::tan(delta) * p.lr_m / p.wheelbase_m(), v * kappa,
      std::clamp(model::straightLineMotorForce(p, ax, v), p.fm_min_n, p.fm_max_n), delta;
  return x;
}

}  // namespace

bool quasiSteadyTrim(const model::VehicleParams& p, double v, double ax, double kappa, model::State& x) {
  x = kinematicState(p, v, ax, kappa);
  // Unknowns w = [v_y, delta, F_M / 1000]; residuals [v_x' - a_x, v_y', r'] of the dynamic model.
  Eigen::Vector3d w(x(X::kVy), x(X::kDelta), x(X::kFm) / 1000.0);
  auto residual = [&](const auto& ww) {
    using T = typename std::decay_t<decltype(ww)>::Scalar;
    model::StateT<T> xs;
    xs << T(0.0), T(0.0), T(v), ww(0), T(v * kappa), 1000.0 * ww(2), ww(1);
    const model::InputT<T> u = model::InputT<T>::Zero();
    const model::StateT<T> dx = model::timeDerivative(p, xs, u, kappa);
    Eigen::Matrix<T, 3, 1> r;
    r << dx(X::kVx) - ax, dx(X::kVy), dx(X::kR);
    return r;
  };
  Eigen::Vector3d r;
  Eigen::Matrix3d jac;
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    model::valueAndJacobian<3, 3>(residual, w, r, jac);
    if (r.cwiseAbs().maxCoeff() < 1e-9 * std::max(1.0, v)) {
      converged = true;
      break;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jac);
    if (!lu.isInvertible()) break;
    Eigen::Vector3d step = -lu.solve(r);
    // Damped: the tyre curve saturates, a full step can jump to its falling branch.
    const double scale = std::max({1.0, std::abs(step(0)) / 0.5, std::abs(step(1)) / 0.05, std::abs(step(2)) / 0.5});
    w += step / scale;
    if (!w.allFinite()) break;
  }
  if (!converged) return false;
  model::State trim;
  trim << 0.0, 0.0, v, w(0), v * kappa, 1000.0 * w(2), w(1);
  if (std::abs(trim(X::kDelta)) > p.delta_max_rad || trim(X::kFm) < p.fm_min_n || trim(X::kFm) > p.fm_max_n) return false;
  const model::TyreForcesT<double> f = model::tyreForces(p, trim);
  if (std::abs(f.alpha_front_rad) > model::peakSlipAngle(p.tyre_front) ||
      std::abs(f.alpha_rear_rad) > model::peakSlipAngle(p.tyre_rear))
    return false;
  x = trim;
  return true;
}

TroInitialGuess troInitialGuess(const model::VehicleParams& p, const PathSamples& path, const SpeedProfile& profile,
                                double vx_min_mps) {
  const int n = path.size();
  TroInitialGuess g;
  g.x.resize(n);
  g.u.resize(n);
  for (int k = 0; k < n; ++k) {
    const double v = std::max(profile.vx_mps[k], vx_min_mps);
    g.trimmed_stages += quasiSteadyTrim(p, v, profile.ax_mps2[k], path.kappa_radpm[k], g.x[k]);
  }
  for (int k = 0; k < n; ++k) {
    const model::State& a = g.x[k];
    const model::State& b = g.x[(k + 1) % n];
    const double dt = path.ds_m / a(X::kVx);
    g.u[k] << std::clamp((b(X::kFm) - a(X::kFm)) / dt, -p.dfm_max_nps, p.dfm_max_nps),
        std::clamp((b(X::kDelta) - a(X::kDelta)) / dt, -p.ddelta_max_radps, p.ddelta_max_radps), 0.0;
  }
  return g;
}

}  // namespace codrive::planning
