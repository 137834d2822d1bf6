#pragma once
// Path constraints of the planning model, all written as g(x) <= 0:
//  - the heading-dependent track constraint (3) (the whole body stays inside the track);
//    n + L_c sin|mu| + W_c cos(mu) <= N_L is split into the two smooth rows with +sin(mu) and
//    -sin(mu), which is exact for |mu| < pi/2 and keeps the derivatives continuous;
//  - the friction ellipses (4) of the front and rear axle, normalised by (lambda D F_N)^2 with
//    each axle's own D;
//  - the motors' power limit on the drive force, 2 F_M v_x within +-P_max;
//  - the longitudinal extremes of the ellipses, |rho F_M| <= lambda D F_N (the axle with less
//    grip). They are implied by
//    the ellipses but, unlike them, stay informative when linearised at F_M = 0 (where the
//    ellipse's slope in F_M vanishes), which keeps real-time iterations from overshooting;
//  - the slip angles stay below their axle's peak, |alpha| <= tan(pi / (2 C)) / B: the ellipse
//    alone also admits the falling branch of the tyre curve past the peak, where the car is
//    unstable, and its slope in alpha vanishes at the peak so a linearisation cannot see it.
#include <array>
#include <cmath>

#include "model/bicycle_model.hpp"

namespace codrive::model {

namespace G {
enum : int {
  kLeftPlus = 0,   ///< n + L_c sin(mu) + W_c cos(mu) - N_L
  kLeftMinus,      ///< n - L_c sin(mu) + W_c cos(mu) - N_L
  kRightPlus,      ///< -n + L_c sin(mu) + W_c cos(mu) - N_R
  kRightMinus,     ///< -n - L_c sin(mu) + W_c cos(mu) - N_R
  kEllipseFront,   ///< ((rho F_M)^2 + F_yF^2) / (lambda D F_NF)^2 - 1
  kEllipseRear,
  kPowerDrive,     ///< 2 F_M v_x / P_max - 1
  kPowerRegen,     ///< -2 F_M v_x / P_max - 1
  kSlipFrontPos,   ///< alpha_F / alpha_peak - 1
  kSlipFrontNeg,   ///< -alpha_F / alpha_peak - 1
  kSlipRearPos,    ///< alpha_R / alpha_peak - 1
  kSlipRearNeg,    ///< -alpha_R / alpha_peak - 1
  kTractionDrive,  ///< rho F_M / (lambda D min(F_NF, F_NR)) - 1
  kTractionBrake,  ///< -rho F_M / (lambda D min(F_NF, F_NR)) - 1
  kSize
};
}
constexpr int kNg = G::kSize;
/// TRO uses the paper's path constraints (track, friction ellipses), the power limit and the
/// slip-angle rows. The slip rows do not move the optimum (|F_y| <= lambda D F_N with lambda < 1
/// already keeps alpha below the peak, and past the peak this tyre still gives more than
/// lambda D), but they keep Ipopt's iterates off the tyre's saturated branch: there the
/// ellipse's gradient vanishes and the restoration phase stalls ("infeasible" on tight hairpins).
/// The traction rows only help real-time linearisations (MPC-Curv).
constexpr int kNgTro = G::kTractionDrive;  // rows before the traction rows

template <class T>
using ConstraintsT = Eigen::Matrix<T, kNg, 1>;

/// Track data at the stage's progress s.
struct PathPoint {
  double kappa_radpm = 0.0;
  double width_left_m = 1.0;   ///< N_L
  double width_right_m = 1.0;  ///< N_R
  double n_ref_m = 0.0;        ///< lateral offset the path cost q_n pulls towards (MPC)
};

template <class T>
void trackConstraints(const VehicleParams& p, const StateT<T>& x, const PathPoint& pp, T* g) {
  using std::cos;
  using std::sin;
  const T n = x(X::kN);
  const T ls = p.corner_length_m * sin(x(X::kMu));
  const T wc = p.corner_width_m * cos(x(X::kMu));
  g[0] = n + ls + wc - pp.width_left_m;
  g[1] = n - ls + wc - pp.width_left_m;
  g[2] = -n + ls + wc - pp.width_right_m;
  g[3] = -n - ls + wc - pp.width_right_m;
}

/// Slip angle of an axle's force peak: C atan(B alpha) = pi / 2.
inline double peakSlipAngle(const AxleTyre& t) { return std::tan(M_PI / (2.0 * t.c_1)) / t.b_1; }

template <class T>
ConstraintsT<T> pathConstraints(const VehicleParams& p, const StateT<T>& x, const PathPoint& pp) {
  ConstraintsT<T> g;
  trackConstraints(p, x, pp, g.data());
  const TyreForcesT<T> f = tyreForces(p, x);
  const T fl = p.ellipse_rho_long * x(X::kFm);
  const T cap_f = p.ellipse_lambda * p.tyre_front.d_1 * f.fn_front_n;
  const T cap_r = p.ellipse_lambda * p.tyre_rear.d_1 * f.fn_rear_n;
  g(G::kEllipseFront) = (fl * fl + f.fy_front_n * f.fy_front_n) / (cap_f * cap_f) - 1.0;
  g(G::kEllipseRear) = (fl * fl + f.fy_rear_n * f.fy_rear_n) / (cap_r * cap_r) - 1.0;
  const T power = 2.0 * x(X::kFm) * x(X::kVx) / p.power_max_w;
  g(G::kPowerDrive) = power - 1.0;
  g(G::kPowerRegen) = -power - 1.0;
  // The axle with the smaller grip D F_N; both loads scale alike with speed, so it is fixed.
  const T cap_min = p.tyre_front.d_1 * p.lr_m <= p.tyre_rear.d_1 * p.lf_m ? cap_f : cap_r;
  g(G::kTractionDrive) = fl / cap_min - 1.0;
  g(G::kTractionBrake) = -fl / cap_min - 1.0;
  const double alpha_peak_front = peakSlipAngle(p.tyre_front);
  const double alpha_peak_rear = peakSlipAngle(p.tyre_rear);
  g(G::kSlipFrontPos) = f.alpha_front_rad / alpha_peak_front - 1.0;
  g(G::kSlipFrontNeg) = -f.alpha_front_rad / alpha_peak_front - 1.0;
  g(G::kSlipRearPos) = f.alpha_rear_rad / alpha_peak_rear - 1.0;
  g(G::kSlipRearNeg) = -f.alpha_rear_rad / alpha_peak_rear - 1.0;
  return g;
}

inline const char* constraintName(int i) {
  static const char* names[] = {"track_left(+mu)", "track_left(-mu)", "track_right(+mu)", "track_right(-mu)",
                                "friction_ellipse_front", "friction_ellipse_rear", "power_drive", "power_regen",
                                "slip_front(+)", "slip_front(-)", "slip_rear(+)", "slip_rear(-)",
                                "traction_drive", "traction_brake"};
  return names[i];
}

/// Box constraints A on states and inputs (the paper's a = [F_M, delta, dF_M, ddelta, M_tv]),
/// plus the model's validity range on the other states.
struct Bounds {
  State x_lo, x_hi;
  Input u_lo, u_hi;
};
Bounds boxBounds(const VehicleParams& p, double vx_min_mps, double vx_max_mps);

}  // namespace codrive::model
