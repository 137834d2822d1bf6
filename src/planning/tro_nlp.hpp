#pragma once
// TRO (problem (6) of the paper) as a stage-wise NLP for the solvers: scaled variables
// z = [x / sx; u / su], forward-Euler steps of the spatial dynamics, the TRO path rows, the stage
// cost, box bounds, and the initial guess. Derivatives by automatic differentiation of the
// templated model; evalStageDerivatives uses the model's structure (below).
#include <algorithm>
#include <cmath>

#include "planning/ad_stage_nlp.hpp"
#include "planning/speed_profile.hpp"
#include "planning/tro.hpp"
#include "planning/tro_initial_guess.hpp"

namespace codrive::planning {

/// Per-stage cost of order one for the solvers.
inline constexpr double kTroCostScale = 0.1;

/// TRO as a stage-wise NLP in scaled variables z = [x / sx; u / su].
class TroNlp : public AdStageNlp<TroNlp, model::kNgTro> {
 public:
  TroNlp(const model::VehicleParams& p, const PathSamples& path, const TroSettings& s, const SpeedProfile& guess)
      : p_(p), path_(path), s_(s), guess_(guess), bounds_(model::boxBounds(p, s.vx_min_mps, std::min(s.vmax_mps, 90.0))) {
    if (!s.torque_vectoring) bounds_.u_lo(model::U::kMtv) = bounds_.u_hi(model::U::kMtv) = 0.0;
    if (s.trim_initial_guess) trim_ = troInitialGuess(p, path, guess, s.vx_min_mps);
    substeps_ = troStageSubsteps(guess.vx_mps, s);
  }

  const std::vector<int>& substeps() const { return substeps_; }

  int stages() const override { return path_.size(); }
  bool periodic() const override { return true; }

  model::PathPoint point(int k) const {
    return {path_.kappa_radpm[k], path_.width_left_m[k], path_.width_right_m[k]};
  }

  template <class T>
  void unscale(const Eigen::Matrix<T, kNz, 1>& z, model::StateT<T>& x, model::InputT<T>& u) const {
    for (int i = 0; i < kNx; ++i) x(i) = z(i) * stateScale()(i);
    for (int i = 0; i < kNu; ++i) u(i) = z(kNx + i) * inputScale()(i);
  }

  /// [F_k(z) (scaled next state); g_k(z)] and the stage cost, for any scalar type.
  template <class T>
  Eigen::Matrix<T, kNx + kNg, 1> stageFunctions(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
    model::StateT<T> x;
    model::InputT<T> u;
    unscale(z, x, u);
    const model::PathPoint pp = point(k);
    Eigen::Matrix<T, kNx + kNg, 1> out;
    out.template tail<kNg>() = model::pathConstraints(p_, x, pp).template head<kNg>();
    const int m = substeps_[k];
    const double h = path_.ds_m / m;
    for (int step = 0; step < m; ++step) {
      const model::StateT<T> dxds = model::spatialDerivative(p_, x, u, pp.kappa_radpm);
      for (int i = 0; i < kNx; ++i) x(i) += h * dxds(i);
    }
    for (int i = 0; i < kNx; ++i) out(i) = x(i) / stateScale()(i);
    return out;
  }
  template <class T>
  T stageCost(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
    model::StateT<T> x;
    model::InputT<T> u;
    unscale(z, x, u);
    return kTroCostScale * model::stageCost(p_, s_.weights, x, u, path_.kappa_radpm[k]);
  }

  /// Values, Jacobians and the Lagrangian's Hessian, using the model's structure: in its dynamic
  /// range (v_x at or above the low-speed blend) the time derivative is affine in u with an input
  /// matrix G(x) that does not involve u, the path rows depend on x alone and the cost's input
  /// part is a diagonal quadratic. So second-order jets run over the 7 states instead of all 10
  /// variables, and the input terms follow by the chain rule:
  ///   F(z) = z_x + ds S^-1 (f0(x) + G u) / s_dot(x).
  /// Below the blend speed, and on stages with substeps (no longer affine in u), the generic
  /// 10-variable pass is used.
  void evalStageDerivatives(int k, const Eigen::VectorXd& zv, double sigma, const Eigen::VectorXd& lam_next,
                            const Eigen::VectorXd& lam_g, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                            Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> cost_grad,
                            Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g,
                            Eigen::Ref<Eigen::MatrixXd> hess) const override {
    const model::LowSpeedBlend blend;
    if (substeps_[k] > 1 || zv(model::X::kVx) * stateScale()(model::X::kVx) < blend.v_dynamic_mps) {
      AdStageNlp::evalStageDerivatives(k, zv, sigma, lam_next, lam_g, cost, next, g, cost_grad, jac_next, jac_g, hess);
      return;
    }
    using J = model::Jet2<kNx>;
    const double kappa = path_.kappa_radpm[k];
    const double ds = path_.ds_m;
    model::StateT<J> x;
    for (int i = 0; i < kNx; ++i) x(i) = J::variable(zv(i), i) * stateScale()(i);
    model::Input u;
    for (int j = 0; j < kNu; ++j) u(j) = zv(kNx + j) * inputScale()(j);
    // G = d f / d u at this state (exact: f is affine in u here).
    model::State xd;
    for (int i = 0; i < kNx; ++i) xd(i) = x(i).v;
    Eigen::Matrix<double, kNx, 1> f_at;
    Eigen::Matrix<double, kNx, kNu> G;
    model::valueAndJacobian<kNu, kNx>(
        [&](const auto& uu) {
          using T = typename std::decay_t<decltype(uu)>::Scalar;
          return model::timeDerivative<T>(p_, xd.cast<T>(), uu, kappa);
        },
        Eigen::Matrix<double, kNu, 1>(u), f_at, G);
    const model::StateT<J> f0 = model::timeDerivative<J>(p_, x, model::InputT<J>::Zero(), kappa);
    const J q = 1.0 / model::progressRate(x, kappa);
    const Eigen::Matrix<double, kNx, 1> Gu = G * u;
    // The Lagrangian's state part; the input terms' x-x curvature enters through q.
    const J c = kTroCostScale * model::stageCost<J>(p_, s_.weights, x, model::InputT<J>::Zero(), kappa);
    cost = c.v;
    J lag = sigma * c;
    double q_weight = 0.0;  // sum_i lam_i ds / sx_i (G u)_i: multiplies q's Hessian
    jac_next.setZero();
    for (int i = 0; i < kNx; ++i) {
      const double w = ds / stateScale()(i);
      const J P = f0(i) * q;
      next(i) = zv(i) + w * (P.v + Gu(i) * q.v);
      for (int j = 0; j < kNx; ++j) jac_next(i, j) = w * (P.g[j] + Gu(i) * q.g[j]);
      jac_next(i, i) += 1.0;
      for (int j = 0; j < kNu; ++j) jac_next(i, kNx + j) = w * G(i, j) * inputScale()(j) * q.v;
      if (lam_next(i) != 0.0) {
        lag += (lam_next(i) * w) * P;
        q_weight += lam_next(i) * w * Gu(i);
      }
    }
    if (q_weight != 0.0) lag += q_weight * q;
    const model::PathPoint pp = point(k);
    const auto gx = model::pathConstraints(p_, x, pp);
    jac_g.setZero();
    for (int i = 0; i < kNg; ++i) {
      g(i) = gx(i).v;
      for (int j = 0; j < kNx; ++j) jac_g(i, j) = gx(i).g[j];
      if (lam_g(i) != 0.0) lag += lam_g(i) * gx(i);
    }
    // Cost: the input part is sum_j kTroCostScale r_j u_j^2.
    const double r[kNu] = {s_.weights.r_dfm, s_.weights.r_ddelta, s_.weights.r_mtv};
    for (int i = 0; i < kNx; ++i) cost_grad(i) = c.g[i];
    hess.setZero();
    for (int j = 0; j < kNu; ++j) {
      const double su = inputScale()(j);
      cost += kTroCostScale * r[j] * u(j) * u(j);
      cost_grad(kNx + j) = 2.0 * kTroCostScale * r[j] * u(j) * su;
      hess(kNx + j, kNx + j) = sigma * 2.0 * kTroCostScale * r[j] * su * su;
    }
    for (int a = 0, p = 0; a < kNx; ++a)
      for (int b = a; b < kNx; ++b, ++p) hess(a, b) = hess(b, a) = lag.h[p];
    // x-u block: sum_i lam_i ds / sx_i G_ij su_j dq/dx.
    for (int j = 0; j < kNu; ++j) {
      double w = 0.0;
      for (int i = 0; i < kNx; ++i) w += lam_next(i) * ds / stateScale()(i) * G(i, j);
      w *= inputScale()(j);
      for (int a = 0; a < kNx; ++a) hess(a, kNx + j) = hess(kNx + j, a) = w * q.g[a];
    }
  }

  void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                   Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const override {
    z_lo.head<kNx>() = bounds_.x_lo.cwiseQuotient(stateScale());
    z_hi.head<kNx>() = bounds_.x_hi.cwiseQuotient(stateScale());
    z_lo.tail<kNu>() = bounds_.u_lo.cwiseQuotient(inputScale());
    z_hi.tail<kNu>() = bounds_.u_hi.cwiseQuotient(inputScale());
    // n also stays between the track edges (implied by the track rows; helps the first steps)
    const double n_band = s_.centre_line_only ? 0.01 : 1e9;
    z_lo(model::X::kN) = -std::min(path_.width_right_m[k], n_band);
    z_hi(model::X::kN) = std::min(path_.width_left_m[k], n_band);
    g_lo.setConstant(-1e20);
    g_hi.setZero();
  }

  void initialGuess(int k, Eigen::Ref<Eigen::VectorXd> z) const override {
    if (s_.trim_initial_guess) {
      z.head<kNx>() = trim_.x[k].cwiseQuotient(stateScale());
      z.tail<kNu>() = trim_.u[k].cwiseQuotient(inputScale());
      return;
    }
    // The speed profile on the centre line with zero lateral states.
    const int n = stages(), k1 = (k + 1) % n;
    const double l = p_.wheelbase_m();
    const double v = std::max(guess_.vx_mps[k], s_.vx_min_mps), v1 = std::max(guess_.vx_mps[k1], s_.vx_min_mps);
    auto fm = [&](int i, double vi) {
      return std::clamp(model::straightLineMotorForce(p_, guess_.ax_mps2[i], vi), p_.fm_min_n, p_.fm_max_n);
    };
    auto delta = [&](int i) { return std::clamp(std::atan(l * path_.kappa_radpm[i]), -p_.delta_max_rad, p_.delta_max_rad); };
    model::State x;
    x << 0.0, 0.0, v, 0.0, v * path_.kappa_radpm[k], fm(k, v), delta(k);
    const double dt = path_.ds_m / v;
    model::Input u;
    u << std::clamp((fm(k1, v1) - fm(k, v)) / dt, -p_.dfm_max_nps, p_.dfm_max_nps),
        std::clamp((delta(k1) - delta(k)) / dt, -p_.ddelta_max_radps, p_.ddelta_max_radps), 0.0;
    z.head<kNx>() = x.cwiseQuotient(stateScale());
    z.tail<kNu>() = u.cwiseQuotient(inputScale());
  }

 private:
  const model::VehicleParams& p_;
  const PathSamples& path_;
  const TroSettings& s_;
  const SpeedProfile& guess_;
  model::Bounds bounds_;
  TroInitialGuess trim_;
  std::vector<int> substeps_;  ///< forward-Euler substeps per stage
};

}  // namespace codrive::planning
