#pragma once
// The paper's curvilinear dynamic bicycle model, equation (1), with the simplified Pacejka tyre
// forces of (2), axle loads including downforce, drag and rolling resistance. Written once,
// templated on the scalar, so doubles and automatic-differentiation types share one source.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "model/state_layout.hpp"
#include "model/vehicle_params.hpp"

namespace Eigen {
template <typename DerType>
class AutoDiffScalar;
}

namespace codrive::model {

namespace detail {
template <class T>
T atanT(const T& x) {
  using std::atan;
  return atan(x);  // Jet2's own for the second-order jets
}
/// Eigen's AutoDiffScalar has no atan, and its atan2 returns dynamic-size derivatives (a heap
/// allocation per call, and the constant's zero derivatives carried through): the derivative
/// 1 / (1 + x^2) directly.
/// (Its value may itself be an AutoDiffScalar: nested second derivatives.)
template <class Der>
Eigen::AutoDiffScalar<Der> atanT(const Eigen::AutoDiffScalar<Der>& x) {
  using Value = std::decay_t<decltype(x.value())>;
  const Value& v = x.value();
  const Value slope = Value(1.0) / (Value(1.0) + v * v);
  return Eigen::AutoDiffScalar<Der>(atanT(v), x.derivatives() * slope);
}
/// C1 smooth step from 0 (x <= a) to 1 (x >= b).
template <class T>
T smoothStep(const T& x, double a, double b) {
  if (x <= a) return T(0.0);
  if (x >= b) return T(1.0);
  const T t = (x - a) / (b - a);
  return t * t * (3.0 - 2.0 * t);
}
}  // namespace detail

/// Axle loads and tyre forces at one state.
template <class T>
struct TyreForcesT {
  T fn_front_n, fn_rear_n;   ///< normal load per axle (weight + downforce)
  T alpha_front_rad, alpha_rear_rad;
  T fy_front_n, fy_rear_n;   ///< lateral force per axle, opposing the slip angle
};

/// Longitudinal speed used in the slip-angle quotients: equals v_x above `floor`, smoothly
/// bounded below by it, so the tyre model stays defined at standstill.
template <class T>
T slipSpeed(const T& vx, double floor_mps = 1.0) {
  using std::sqrt;
  return 0.5 * (vx + sqrt(vx * vx + floor_mps * floor_mps));
}

/// D sin(C atan(B alpha)): the axle's lateral force per unit normal load, along the slip angle.
template <class T>
T normalisedLateralForce(const AxleTyre& t, const T& alpha) {
  using std::sin;
  return t.d_1 * sin(t.c_1 * detail::atanT(T(t.b_1 * alpha)));
}

template <class T>
TyreForcesT<T> tyreForces(const VehicleParams& p, const StateT<T>& x) {
  const T vx = x(X::kVx), vy = x(X::kVy), r = x(X::kR), delta = x(X::kDelta);
  const double l = p.wheelbase_m();
  const T fn_net = p.mass_kg * VehicleParams::kGravity_mps2 + p.lift_coeff_ns2pm2 * vx * vx;
  TyreForcesT<T> f;
  f.fn_front_n = fn_net * (p.lr_m / l);
  f.fn_rear_n = fn_net * (p.lf_m / l);
  const T vs = slipSpeed(vx);
  f.alpha_front_rad = detail::atanT(T((vy + p.lf_m * r) / vs)) - delta;
  f.alpha_rear_rad = detail::atanT(T((vy - p.lr_m * r) / vs));
  // The paper's slip angle is positive when the wheel moves to the left of where it points, so
  // the force that opposes it carries a minus sign (fssim writes C < 0 for the same effect).
  f.fy_front_n = -f.fn_front_n * normalisedLateralForce(p.tyre_front, f.alpha_front_rad);
  f.fy_rear_n = -f.fn_rear_n * normalisedLateralForce(p.tyre_rear, f.alpha_rear_rad);
  return f;
}

/// Progress rate s_dot along the reference path of curvature kappa (1/m).
template <class T>
T progressRate(const StateT<T>& x, double kappa) {
  using std::cos;
  using std::sin;
  return (x(X::kVx) * cos(x(X::kMu)) - x(X::kVy) * sin(x(X::kMu))) / (1.0 - x(X::kN) * kappa);
}

/// Low-speed handling: below these speeds the dynamic model's v_y and r equations are blended
/// into the kinematic bicycle model's, so that a standing start is well posed.
struct LowSpeedBlend {
  double v_kinematic_mps = 1.5;  ///< pure kinematic at and below
  double v_dynamic_mps = 3.0;    ///< pure dynamic at and above
};

/// The kinematic bicycle's lateral velocity and yaw rate at v_x and steering tan(delta).
template <class T>
struct KinematicMotionT {
  T vy_mps, r_radps;
};
template <class T>
KinematicMotionT<T> kinematicMotion(const VehicleParams& p, const T& vx, const T& tan_delta) {
  const double l = p.wheelbase_m();
  return {vx * tan_delta * (p.lr_m / l), vx * tan_delta / l};
}

/// The motor force F_M that accelerates the car at a_x on a straight at v_x: F_M drives both
/// axles (m v_x' = 2 F_M - rolling resistance - drag at delta = 0, rolling).
inline double straightLineMotorForce(const VehicleParams& p, double ax_mps2, double vx_mps) {
  return 0.5 * (p.mass_kg * ax_mps2 + p.rolling_resistance_n + p.drag_coeff_ns2pm2 * vx_mps * vx_mps);
}

/// Continuous-time dynamics x_dot = f_t^c(x, u; kappa) of equation (1) (reduced state; the
/// s-equation is progressRate()).
template <class T>
StateT<T> timeDerivative(const VehicleParams& p, const StateT<T>& x, const InputT<T>& u, double kappa,
                         const LowSpeedBlend& blend = {}) {
  using std::cos;
  using std::sin;
  const T mu = x(X::kMu), vx = x(X::kVx), vy = x(X::kVy), r = x(X::kR), fm = x(X::kFm), delta = x(X::kDelta);
  const TyreForcesT<T> f = tyreForces(p, x);
  const T s_dot = progressRate(x, kappa);
  const T f_fric = p.rolling_resistance_n * detail::smoothStep(vx, 0.0, 0.5) + p.drag_coeff_ns2pm2 * vx * vx;
  const T cd = cos(delta), sd = sin(delta);

  StateT<T> dx;
  dx(X::kN) = vx * sin(mu) + vy * cos(mu);
  dx(X::kMu) = r - kappa * s_dot;
  dx(X::kVx) = (fm * (1.0 + cd) - f.fy_front_n * sd + p.mass_kg * vy * r - f_fric) / p.mass_kg;
  const T vy_dot_dyn = (f.fy_rear_n + fm * sd + f.fy_front_n * cd - p.mass_kg * vx * r) / p.mass_kg;
  const T r_dot_dyn = ((fm * sd + f.fy_front_n * cd) * p.lf_m - f.fy_rear_n * p.lr_m + u(U::kMtv)) / p.yaw_inertia_kgm2;
  dx(X::kFm) = u(U::kDFm);
  dx(X::kDelta) = u(U::kDDelta);

  const T w = detail::smoothStep(vx, blend.v_kinematic_mps, blend.v_dynamic_mps);
  if (w >= 1.0) {
    dx(X::kVy) = vy_dot_dyn;
    dx(X::kR) = r_dot_dyn;
    return dx;
  }
  // Kinematic bicycle: v_y = v_x tan(delta) l_R / l, r = v_x tan(delta) / l; relax towards them.
  const double l = p.wheelbase_m();
  const T tan_d = sin(delta) / cd;
  const T dtan = u(U::kDDelta) / (cd * cd);
  const T vx_dot = dx(X::kVx);
  constexpr double kRelax_1ps = 10.0;  // pulls v_y and r onto the kinematic manifold
  const KinematicMotionT<T> kin = kinematicMotion(p, vx, tan_d);
  const T vy_kin = kin.vy_mps, r_kin = kin.r_radps;
  const T vy_dot_kin = (vx_dot * tan_d + vx * dtan) * (p.lr_m / l) + kRelax_1ps * (vy_kin - vy);
  const T r_dot_kin = (vx_dot * tan_d + vx * dtan) / l + kRelax_1ps * (r_kin - r);
  dx(X::kVy) = w * vy_dot_dyn + (1.0 - w) * vy_dot_kin;
  dx(X::kR) = w * r_dot_dyn + (1.0 - w) * r_dot_kin;
  return dx;
}

/// The state the low-speed model can start from: below v_kinematic the model's v_y and r follow
/// the kinematic bicycle, so measured values there are only sensor noise over a tiny v_x (and a
/// noisy v_y / v_x is a large, meaningless slip angle); between the two speeds they are blended
/// with the model's own weight, above v_dynamic the state is returned unchanged. A braking
/// force fades out towards standstill, as the car's does (a wheel at rest cannot brake further).
inline State lowSpeedConsistentState(const VehicleParams& p, const State& x, const LowSpeedBlend& blend) {
  const double w = detail::smoothStep(x(X::kVx), blend.v_kinematic_mps, blend.v_dynamic_mps);
  if (w >= 1.0) return x;
  const double vx = std::max(x(X::kVx), 0.0);
  const KinematicMotionT<double> kin = kinematicMotion(p, vx, std::tan(x(X::kDelta)));
  State out = x;
  out(X::kVy) = w * x(X::kVy) + (1.0 - w) * kin.vy_mps;
  out(X::kR) = w * x(X::kR) + (1.0 - w) * kin.r_radps;
  if (x(X::kFm) < 0.0) out(X::kFm) = x(X::kFm) * detail::smoothStep(vx, 0.0, blend.v_kinematic_mps);
  return out;
}

/// Spatial-domain dynamics dx/ds = f_t^c / s_dot, equation (5) of the paper.
template <class T>
StateT<T> spatialDerivative(const VehicleParams& p, const StateT<T>& x, const InputT<T>& u, double kappa) {
  return timeDerivative(p, x, u, kappa) / progressRate(x, kappa);
}

/// Kinematic and dynamic side-slip angles of the paper's regulariser B(x).
template <class T>
T sideSlipDifference(const VehicleParams& p, const StateT<T>& x) {
  const T beta_kin = detail::atanT(T(x(X::kDelta) * (p.lr_m / p.wheelbase_m())));
  const T beta_dyn = detail::atanT(T(x(X::kVy) / slipSpeed(x(X::kVx))));
  return beta_dyn - beta_kin;
}

}  // namespace codrive::model
