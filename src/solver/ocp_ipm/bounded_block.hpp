#pragma once
// A vector of variables with (possibly one-sided or infinite) bounds lo <= v <= hi and the
// multipliers of those bounds: the pieces of the interior-point method that act variable by
// variable (barrier, its Hessian Sigma, complementarity, fraction to the boundary).
#include <Eigen/Core>

namespace codrive::solver {

struct BoundedBlock {
  Eigen::VectorXd v, lo, hi;           ///< value, bounds (relaxed)
  Eigen::VectorXd has_lo, has_hi;      ///< 1 for a finite side, 0 else
  /// 1 for a variable whose bounds coincide (with fixing allowed): no barrier, but a stiff
  /// quadratic pin to its value, so it stays there up to its gradient / pin_stiffness (in the
  /// spirit of Ipopt's make_parameter; a relaxed pair of bounds would make the barrier singular).
  Eigen::VectorXd fixed;
  static constexpr double kDefaultPinStiffness = 1e10;
  Eigen::VectorXd pin_stiffness;       ///< per variable, kDefaultPinStiffness unless set
  Eigen::VectorXd zl, zu;              ///< bound multipliers (0 on infinite sides)
  Eigen::VectorXd dv, dzl, dzu;        ///< Newton step
  Eigen::VectorXd trial;               ///< v + alpha dv

  void resize(int n);
  /// Bounds from the problem: |b| >= 1e19 is infinite; finite ones relaxed by `relax` (relative).
  /// With allow_fixed, coinciding bounds fix the variable instead.
  void setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double relax, bool allow_fixed = false);
  /// Moves v strictly inside its bounds (Ipopt's bound_push) and sets unit bound multipliers.
  void pushInside(double push);

  /// -mu sum log(slacks) at x, plus Ipopt's small linear term on one-sided variables and the
  /// fixed variables' pins.
  double barrier(const Eigen::VectorXd& x, double mu) const;
  /// Gradient of the barrier at v: -mu / (v - lo) + mu / (hi - v) (and the linear term's).
  void barrierGradient(double mu, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Primal-dual barrier Hessian zl / (v - lo) + zu / (hi - v) (the stiff diagonal for a fixed variable).
  void sigma(Eigen::Ref<Eigen::VectorXd> out) const;
  /// Bound multiplier steps from the primal step dv.
  void multiplierStep(double mu);
  /// Largest alpha in (0, alpha] that keeps a fraction tau of every slack (primal: v; dual: z).
  double maxPrimalStep(double tau, double alpha) const;
  double maxDualStep(double tau, double alpha) const;
  /// Ipopt's safeguard: keeps z within [mu / (kappa s), kappa mu / s] of its slack s.
  void clampMultipliers(double mu, double kappa);
  double complementarityError(double mu) const;  ///< max |s z - mu| over finite sides
  double multiplierSum() const;                  ///< sum |zl| + |zu|
  int sides() const;
};

}  // namespace codrive::solver
