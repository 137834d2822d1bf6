#pragma once
// The derivative plumbing shared by TRO and MPC-Curv: a problem provides its stage functions
// once, templated on the scalar (`stageFunctions<T>(k, z)` = [next state; path constraints] and
// `stageCost<T>(k, z)`), and this base turns them into the values, Jacobians and Hessians the
// solvers ask for, by forward-mode automatic differentiation (CRTP, no virtual call inside).
#include "model/autodiff.hpp"
#include "model/constraints.hpp"
#include "solver/nlp/ocp_nlp.hpp"

namespace codrive::planning {

/// Ng: the path-constraint rows the problem uses (stageFunctions returns kNx + Ng values).
template <class Derived, int Ng = model::kNg>
class AdStageNlp : public solver::OcpNlp {
 public:
  static constexpr int kNx = model::kNx, kNu = model::kNu, kNg = Ng, kNz = model::kNz;
  using Z = Eigen::Matrix<double, kNz, 1>;

  int nx() const override { return kNx; }
  int nu() const override { return kNu; }
  int ng() const override { return kNg; }

  void evalStage(int k, const Eigen::VectorXd& zv, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                 Eigen::Ref<Eigen::VectorXd> g) const override {
    const Z z = zv;
    const auto out = self().template stageFunctions<double>(k, z);
    next = out.template head<kNx>();
    g = out.template tail<kNg>();
    cost = self().template stageCost<double>(k, z);
  }

  void evalStageJacobian(int k, const Eigen::VectorXd& zv, Eigen::Ref<Eigen::VectorXd> cost_grad,
                         Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g) const override {
    double cost;
    Eigen::Matrix<double, kNx, 1> next;
    Eigen::Matrix<double, kNg, 1> g;
    evalStageLinearization(k, zv, cost, next, g, cost_grad, jac_next, jac_g);
  }

  void evalStageLinearization(int k, const Eigen::VectorXd& zv, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                              Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> cost_grad,
                              Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g) const override {
    const Z z = zv;
    Eigen::Matrix<double, kNx + kNg + 1, 1> val;
    Eigen::Matrix<double, kNx + kNg + 1, kNz> jac;
    model::valueAndJacobian<kNz, kNx + kNg + 1>(
        [&](const auto& zz) {
          using T = typename std::decay_t<decltype(zz)>::Scalar;
          Eigen::Matrix<T, kNx + kNg + 1, 1> out;
          out.template head<kNx + kNg>() = self().stageFunctions(k, zz);
          out(kNx + kNg) = self().stageCost(k, zz);
          return out;
        },
        z, val, jac);
    jac_next = jac.template topRows<kNx>();
    jac_g = jac.template middleRows<kNg>(kNx);
    cost_grad = jac.row(kNx + kNg).transpose();
    next = val.template head<kNx>();
    g = val.template segment<kNg>(kNx);
    cost = val(kNx + kNg);
  }

  /// Hessian of sigma l + lam_next^T F + lam_g^T g (exact, second-order forward mode).
  void evalStageHessian(int k, const Eigen::VectorXd& zv, double sigma, const Eigen::VectorXd& lam_next,
                        const Eigen::VectorXd& lam_g, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    hessianOf(zv, hess, [&](const auto& zz) {
      using T = typename std::decay_t<decltype(zz)>::Scalar;
      const auto out = self().stageFunctions(k, zz);
      T lag = sigma * self().stageCost(k, zz);
      for (int i = 0; i < kNx; ++i) lag += lam_next(i) * out(i);
      for (int i = 0; i < kNg; ++i) lag += lam_g(i) * out(kNx + i);
      return lag;
    });
  }

  /// Values, Jacobians and the Lagrangian's Hessian from one second-order pass.
  void evalStageDerivatives(int k, const Eigen::VectorXd& zv, double sigma, const Eigen::VectorXd& lam_next,
                            const Eigen::VectorXd& lam_g, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                            Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> cost_grad,
                            Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g,
                            Eigen::Ref<Eigen::MatrixXd> hess) const override {
    using J = model::Jet2<kNz>;
    Eigen::Matrix<J, kNz, 1> za;
    for (int i = 0; i < kNz; ++i) za(i) = J::variable(zv(i), i);
    const Eigen::Matrix<J, kNx + kNg, 1> out = self().stageFunctions(k, za);
    const J c = self().stageCost(k, za);
    J lag = sigma * c;
    for (int i = 0; i < kNx; ++i) {
      next(i) = out(i).v;
      for (int j = 0; j < kNz; ++j) jac_next(i, j) = out(i).g[j];
      if (lam_next(i) != 0.0) lag += lam_next(i) * out(i);
    }
    for (int i = 0; i < kNg; ++i) {
      const J& gi = out(kNx + i);
      g(i) = gi.v;
      for (int j = 0; j < kNz; ++j) jac_g(i, j) = gi.g[j];
      if (lam_g(i) != 0.0) lag += lam_g(i) * gi;
    }
    cost = c.v;
    for (int j = 0; j < kNz; ++j) cost_grad(j) = c.g[j];
    for (int i = 0, p = 0; i < kNz; ++i)
      for (int j = i; j < kNz; ++j, ++p) hess(i, j) = hess(j, i) = lag.h[p];
  }

  void evalStageCostHessian(int k, const Eigen::VectorXd& zv, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    hessianOf(zv, hess, [&](const auto& zz) { return self().stageCost(k, zz); });
  }

 protected:
  template <class F>
  static void hessianOf(const Eigen::VectorXd& zv, Eigen::Ref<Eigen::MatrixXd> hess, const F& f) {
    const Z z = zv;
    double v;
    Z grad;
    Eigen::Matrix<double, kNz, kNz> h;
    model::valueGradientHessian<kNz>(f, z, v, grad, h);
    hess = h;
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace codrive::planning
