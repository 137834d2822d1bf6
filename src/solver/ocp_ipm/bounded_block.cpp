#include "solver/ocp_ipm/bounded_block.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::solver {

namespace {
constexpr double kInfinity = 1e19;
/// Ipopt's kappa_d: a linear barrier term on variables bounded on one side only, so that the
/// barrier problem stays bounded along them.
constexpr double kKappaD = 1e-5;
}

void BoundedBlock::resize(int n) {
  for (Eigen::VectorXd* x : {&v, &lo, &hi, &has_lo, &has_hi, &fixed, &zl, &zu, &dv, &dzl, &dzu, &trial}) x->setZero(n);
  pin_stiffness.setConstant(n, kDefaultPinStiffness);
}

void BoundedBlock::setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double relax, bool allow_fixed) {
  for (int i = 0; i < v.size(); ++i) {
    fixed(i) = allow_fixed && lower(i) > -kInfinity && upper(i) < kInfinity && lower(i) == upper(i) ? 1.0 : 0.0;
    if (fixed(i) > 0) {
      has_lo(i) = has_hi(i) = 0.0;
      lo(i) = hi(i) = lower(i);
      continue;
    }
    has_lo(i) = lower(i) > -kInfinity ? 1.0 : 0.0;
    has_hi(i) = upper(i) < kInfinity ? 1.0 : 0.0;
    lo(i) = has_lo(i) > 0 ? lower(i) - relax * std::max(1.0, std::abs(lower(i))) : -1e300;
    hi(i) = has_hi(i) > 0 ? upper(i) + relax * std::max(1.0, std::abs(upper(i))) : 1e300;
  }
}

void BoundedBlock::pushInside(double push) {
  for (int i = 0; i < v.size(); ++i) {
    if (fixed(i) > 0) v(i) = lo(i);
    const bool l = has_lo(i) > 0, h = has_hi(i) > 0;
    if (l && h) {
      const double gap = hi(i) - lo(i);
      const double pl = std::min(push * std::max(1.0, std::abs(lo(i))), 0.5 * gap);
      const double ph = std::min(push * std::max(1.0, std::abs(hi(i))), 0.5 * gap);
      v(i) = std::clamp(v(i), lo(i) + pl, hi(i) - ph);
    } else if (l) {
      v(i) = std::max(v(i), lo(i) + push * std::max(1.0, std::abs(lo(i))));
    } else if (h) {
      v(i) = std::min(v(i), hi(i) - push * std::max(1.0, std::abs(hi(i))));
    }
    zl(i) = has_lo(i);
    zu(i) = has_hi(i);
  }
}

double BoundedBlock::barrier(const Eigen::VectorXd& x, double mu) const {
  double b = 0.0;
  for (int i = 0; i < x.size(); ++i) {
    if (has_lo(i) > 0) b -= std::log(x(i) - lo(i));
    if (has_hi(i) > 0) b -= std::log(hi(i) - x(i));
    if (has_lo(i) > 0 && has_hi(i) == 0) b += kKappaD * (x(i) - lo(i));
    if (has_hi(i) > 0 && has_lo(i) == 0) b += kKappaD * (hi(i) - x(i));
  }
  double pin = 0.0;
  for (int i = 0; i < x.size(); ++i)
    if (fixed(i) > 0) pin += 0.5 * pin_stiffness(i) * (x(i) - lo(i)) * (x(i) - lo(i));
  return mu * b + pin;
}

void BoundedBlock::barrierGradient(double mu, Eigen::Ref<Eigen::VectorXd> out) const {
  for (int i = 0; i < v.size(); ++i) {
    double g = 0.0;
    if (has_lo(i) > 0) g -= mu / (v(i) - lo(i));
    if (has_hi(i) > 0) g += mu / (hi(i) - v(i));
    if (has_lo(i) > 0 && has_hi(i) == 0) g += kKappaD * mu;
    if (has_hi(i) > 0 && has_lo(i) == 0) g -= kKappaD * mu;
    if (fixed(i) > 0) g = pin_stiffness(i) * (v(i) - lo(i));
    out(i) = g;
  }
}

void BoundedBlock::sigma(Eigen::Ref<Eigen::VectorXd> out) const {
  for (int i = 0; i < v.size(); ++i) {
    double s = 0.0;
    if (has_lo(i) > 0) s += zl(i) / (v(i) - lo(i));
    if (has_hi(i) > 0) s += zu(i) / (hi(i) - v(i));
    if (fixed(i) > 0) s = pin_stiffness(i);
    out(i) = s;
  }
}

void BoundedBlock::multiplierStep(double mu) {
  for (int i = 0; i < v.size(); ++i) {
    if (has_lo(i) > 0) {
      const double sl = v(i) - lo(i);
      dzl(i) = (mu - zl(i) * dv(i)) / sl - zl(i);
    } else {
      dzl(i) = 0.0;
    }
    if (has_hi(i) > 0) {
      const double su = hi(i) - v(i);
      dzu(i) = (mu + zu(i) * dv(i)) / su - zu(i);
    } else {
      dzu(i) = 0.0;
    }
  }
}

double BoundedBlock::maxPrimalStep(double tau, double alpha) const {
  for (int i = 0; i < v.size(); ++i) {
    if (has_lo(i) > 0 && dv(i) < 0.0) alpha = std::min(alpha, -tau * (v(i) - lo(i)) / dv(i));
    if (has_hi(i) > 0 && dv(i) > 0.0) alpha = std::min(alpha, tau * (hi(i) - v(i)) / dv(i));
  }
  return alpha;
}

double BoundedBlock::maxDualStep(double tau, double alpha) const {
  for (int i = 0; i < v.size(); ++i) {
    if (has_lo(i) > 0 && dzl(i) < 0.0) alpha = std::min(alpha, -tau * zl(i) / dzl(i));
    if (has_hi(i) > 0 && dzu(i) < 0.0) alpha = std::min(alpha, -tau * zu(i) / dzu(i));
  }
  return alpha;
}

void BoundedBlock::clampMultipliers(double mu, double kappa) {
  for (int i = 0; i < v.size(); ++i) {
    if (has_lo(i) > 0) {
      const double sl = v(i) - lo(i);
      zl(i) = std::clamp(zl(i), mu / (kappa * sl), kappa * mu / sl);
    }
    if (has_hi(i) > 0) {
      const double su = hi(i) - v(i);
      zu(i) = std::clamp(zu(i), mu / (kappa * su), kappa * mu / su);
    }
  }
}

double BoundedBlock::complementarityError(double mu) const {
  double e = 0.0;
  for (int i = 0; i < v.size(); ++i) {
    if (has_lo(i) > 0) e = std::max(e, std::abs((v(i) - lo(i)) * zl(i) - mu));
    if (has_hi(i) > 0) e = std::max(e, std::abs((hi(i) - v(i)) * zu(i) - mu));
  }
  return e;
}

double BoundedBlock::multiplierSum() const { return zl.cwiseAbs().sum() + zu.cwiseAbs().sum(); }

int BoundedBlock::sides() const { return static_cast<int>(has_lo.sum() + has_hi.sum()); }

}  // namespace codrive::solver
