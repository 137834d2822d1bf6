#include "control/torque_allocator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace codrive::control {
namespace {

constexpr double kMomentWeight = 1e3;     // yaw moment before total torque
constexpr double kTotalWeight = 1.0;
constexpr double kClosenessWeight = 1e-6; // picks the split nearest the nominal one

/// Yaw moment per unit torque at each wheel.
Eigen::Vector4d momentArms_1pm(double delta_rad, const WheelGeometry& g, double radius_m) {
  const double half_track_m = 0.5 * g.track_width_m;
  const double c = std::cos(delta_rad);
  const double s = std::sin(delta_rad);
  // Force F along heading (cos d, sin d) at (x, y): M = x F sin d - y F cos d.
  return Eigen::Vector4d(g.lf_m * s - half_track_m * c, g.lf_m * s + half_track_m * c,
                         -half_track_m, half_track_m) /
         radius_m;
}

/// The weighted problem meets total and moment only up to the weights' ratio. With the limited
/// wheels fixed, if the free wheels can meet both exactly inside their limits, take the
/// minimum-change such solution: it is the exact lexicographic optimum.
void polishOnFreeWheels(Eigen::Vector4d& tau, const Eigen::Vector4d& lo, const Eigen::Vector4d& hi,
                        const Eigen::Vector4d& arms, double total, double moment,
                        const Eigen::Vector4d& tau_nominal) {
  Eigen::Vector4d free_mask = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) free_mask[i] = (tau[i] > lo[i] && tau[i] < hi[i]) ? 1.0 : 0.0;
  if (free_mask.sum() < 2.0) return;
  Eigen::Matrix<double, 2, 4> a;
  a.row(0) = free_mask.transpose();
  a.row(1) = arms.cwiseProduct(free_mask).transpose();
  const Eigen::Vector4d fixed = tau.cwiseProduct(Eigen::Vector4d::Ones() - free_mask);
  const Eigen::Vector2d rhs(total - fixed.sum(), moment - arms.dot(fixed));
  const Eigen::Vector4d start = tau_nominal.cwiseProduct(free_mask);
  const Eigen::Matrix2d gram = a * a.transpose();
  const double scale = gram.cwiseAbs().maxCoeff();
  if (std::abs(gram.determinant()) < 1e-9 * scale * scale) return;  // e.g. only one side free
  const Eigen::Vector4d x = start + a.transpose() * gram.inverse() * (rhs - a * start);
  const Eigen::Vector4d candidate = fixed + x;
  for (int i = 0; i < 4; ++i) {
    if (!(candidate[i] >= lo[i] && candidate[i] <= hi[i])) return;
  }
  tau = candidate;
}

/// The normal loads to split by: an equal split when any is not finite or not positive.
WheelArray usableLoads(const WheelArray& normal_load_n) {
  WheelArray fz = normal_load_n;
  bool loads_ok = true;
  for (double f : fz) loads_ok = loads_ok && std::isfinite(f) && f > 0.0;
  if (!loads_ok) fz.fill(1.0);
  return fz;
}

/// The wheel limits as a box lo <= hi (a non-finite limit counts as zero).
void wheelLimitBox(const WheelArray& lower_nm, const WheelArray& upper_nm, Eigen::Vector4d& lo, Eigen::Vector4d& hi) {
  for (int i = 0; i < 4; ++i) {
    const double a = std::isfinite(lower_nm[i]) ? lower_nm[i] : 0.0;
    const double b = std::isfinite(upper_nm[i]) ? upper_nm[i] : 0.0;
    lo[i] = std::min(a, b);
    hi[i] = std::max(a, b);
  }
}

/// The stationary point of the weighted problem with each wheel free (0), on its lower (1) or
/// upper (2) limit, as the base-3 digits of `code` say.
Eigen::Vector4d activeSetPoint(int code, const Eigen::Matrix4d& hessian, const Eigen::Vector4d& gradient_rhs,
                               const Eigen::Vector4d& lo, const Eigen::Vector4d& hi) {
  int state[4];
  int c = code;
  for (int i = 0; i < 4; ++i) {
    state[i] = c % 3;
    c /= 3;
  }
  Eigen::Matrix4d system;
  Eigen::Vector4d rhs;
  for (int i = 0; i < 4; ++i) {
    if (state[i] == 0) {
      system.row(i) = hessian.row(i);
      rhs[i] = gradient_rhs[i];
    } else {
      system.row(i) = Eigen::RowVector4d::Unit(i);
      rhs[i] = state[i] == 1 ? lo[i] : hi[i];
    }
  }
  return system.partialPivLu().solve(rhs);
}

/// Step 4 when tau breaks a limit: the box-constrained least-squares optimum (moment, then total,
/// then closeness to tau), best over the 81 active sets.
Eigen::Vector4d boxLimitedSplit(const Eigen::Vector4d& tau, const Eigen::Vector4d& lo, const Eigen::Vector4d& hi,
                                const Eigen::Vector4d& arms, double total, double moment) {
  const Eigen::Vector4d ones = Eigen::Vector4d::Ones();
  const Eigen::Matrix4d hessian = kMomentWeight * arms * arms.transpose() +
                                  kTotalWeight * ones * ones.transpose() +
                                  kClosenessWeight * Eigen::Matrix4d::Identity();
  const Eigen::Vector4d gradient_rhs =
      kMomentWeight * moment * arms + kTotalWeight * total * ones + kClosenessWeight * tau;
  auto cost = [&](const Eigen::Vector4d& x) {
    const double em = arms.dot(x) - moment;
    const double et = ones.dot(x) - total;
    return kMomentWeight * em * em + kTotalWeight * et * et +
           kClosenessWeight * (x - tau).squaredNorm();
  };
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector4d best = tau.cwiseMax(lo).cwiseMin(hi);  // always feasible fallback
  const double tolerance_nm = 1e-9 * (1.0 + hi.cwiseAbs().maxCoeff() + lo.cwiseAbs().maxCoeff());
  // Each wheel free (0), on its lower (1) or upper (2) limit: the optimum is one of these.
  for (int code = 0; code < 81; ++code) {
    const Eigen::Vector4d x = activeSetPoint(code, hessian, gradient_rhs, lo, hi);
    bool feasible = x.allFinite();
    for (int i = 0; i < 4 && feasible; ++i) {
      feasible = x[i] >= lo[i] - tolerance_nm && x[i] <= hi[i] + tolerance_nm;
    }
    if (!feasible) continue;
    const Eigen::Vector4d clipped = x.cwiseMax(lo).cwiseMin(hi);
    const double j = cost(clipped);
    if (j < best_cost) {
      best_cost = j;
      best = clipped;
    }
  }
  return best;
}

}  // namespace

double wheelYawMoment_nm(const WheelArray& torque_nm, double delta_rad,
                         const WheelGeometry& geometry, double wheel_radius_m) {
  const Eigen::Vector4d arms = momentArms_1pm(delta_rad, geometry, wheel_radius_m);
  return arms.dot(Eigen::Vector4d(torque_nm[0], torque_nm[1], torque_nm[2], torque_nm[3]));
}

TorqueAllocator::TorqueAllocator(const WheelGeometry& geometry, double wheel_radius_m)
    : geometry_(geometry), wheel_radius_m_(wheel_radius_m) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(geometry.lf_m) || !positive(geometry.lr_m) || !positive(geometry.track_width_m) ||
      !positive(wheel_radius_m)) {
    throw InputError("", 0, "torque allocator: geometry and wheel radius must be positive");
  }
}

TorqueAllocation TorqueAllocator::allocate(double total_torque_nm, double yaw_moment_nm,
                                           const WheelArray& normal_load_n, double delta_rad,
                                           const WheelArray& lower_nm,
                                           const WheelArray& upper_nm) const {
  const double total = std::isfinite(total_torque_nm) ? total_torque_nm : 0.0;
  const double moment = std::isfinite(yaw_moment_nm) ? yaw_moment_nm : 0.0;
  const double delta = std::isfinite(delta_rad) ? delta_rad : 0.0;

  const WheelArray fz = usableLoads(normal_load_n);
  const double fz_sum = fz[0] + fz[1] + fz[2] + fz[3];

  TorqueAllocation out;
  // 1. load-proportional base split.
  for (int i = 0; i < 4; ++i) out.base_torque_nm[i] = total * fz[i] / fz_sum;

  // 2.-3. torque differences for the missing moment, shared by axle load.
  const Eigen::Vector4d arms = momentArms_1pm(delta, geometry_, wheel_radius_m_);
  const Eigen::Vector4d base(out.base_torque_nm[0], out.base_torque_nm[1], out.base_torque_nm[2],
                             out.base_torque_nm[3]);
  const double missing_nm = moment - arms.dot(base);
  const double front_share = (fz[kFL] + fz[kFR]) / fz_sum;
  const double rear_share = 1.0 - front_share;
  // Moment of the pattern [d, -d] per axle: front -d t cos(delta) / R, rear -d t / R.
  const double cos_delta = std::max(std::cos(delta), 0.1);  // |delta| is far below pi/2
  out.delta_front_nm =
      -front_share * missing_nm * wheel_radius_m_ / (geometry_.track_width_m * cos_delta);
  out.delta_rear_nm = -rear_share * missing_nm * wheel_radius_m_ / geometry_.track_width_m;
  Eigen::Vector4d tau = base + Eigen::Vector4d(out.delta_front_nm, -out.delta_front_nm,
                                               out.delta_rear_nm, -out.delta_rear_nm);
  const Eigen::Vector4d tau_nominal = tau;

  // 4. wheel limits.
  Eigen::Vector4d lo, hi;
  wheelLimitBox(lower_nm, upper_nm, lo, hi);
  bool inside = true;
  for (int i = 0; i < 4; ++i) inside = inside && tau[i] >= lo[i] && tau[i] <= hi[i];
  if (!inside) {
    out.limited = true;
    tau = boxLimitedSplit(tau, lo, hi, arms, total, moment);
    polishOnFreeWheels(tau, lo, hi, arms, total, moment, tau_nominal);
  }

  for (int i = 0; i < 4; ++i) {
    out.torque_nm[i] = tau[i];
    out.at_limit[i] = out.limited && (tau[i] <= lo[i] || tau[i] >= hi[i]);
  }
  out.total_nm = tau.sum();
  out.yaw_moment_nm = arms.dot(tau);
  return out;
}

}  // namespace codrive::control
