#pragma once
// Path constraints of the planning model, all written as g(x) <= 0:
//  - the heading-dependent track constraint (3) (the whole body stays inside the track);
//    n + L_c sin|mu| + W_c cos(mu) <= N_L is split into the two smooth rows with +sin(mu) and
//    -sin(mu), which is exact for |mu| < pi/2 and keeps the derivatives continuous;
//  - the friction ellipses (4) of the front and rear axle, normalised by (lambda D F_N)^2;
//  - the motors' power limit on the drive force, 2 F_M v_x within +-P_max.
#include <array>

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
  kSize
};
}
constexpr int kNg = G::kSize;

template <class T>
using ConstraintsT = Eigen::Matrix<T, kNg, 1>;

/// Track data at the stage's progress s.
struct PathPoint {
  double kappa_radpm = 0.0;
  double width_left_m = 1.0;   ///< N_L
  double width_right_m = 1.0;  ///< N_R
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

template <class T>
ConstraintsT<T> pathConstraints(const VehicleParams& p, const StateT<T>& x, const PathPoint& pp) {
  ConstraintsT<T> g;
  trackConstraints(p, x, pp, g.data());
  const TyreForcesT<T> f = tyreForces(p, x);
  const T fl = p.ellipse_rho_long * x(X::kFm);
  const T cap_f = p.ellipse_lambda * p.pacejka_d * f.fn_front_n;
  const T cap_r = p.ellipse_lambda * p.pacejka_d * f.fn_rear_n;
  g(G::kEllipseFront) = (fl * fl + f.fy_front_n * f.fy_front_n) / (cap_f * cap_f) - 1.0;
  g(G::kEllipseRear) = (fl * fl + f.fy_rear_n * f.fy_rear_n) / (cap_r * cap_r) - 1.0;
  const T power = 2.0 * x(X::kFm) * x(X::kVx) / p.power_max_w;
  g(G::kPowerDrive) = power - 1.0;
  g(G::kPowerRegen) = -power - 1.0;
  return g;
}

inline const char* constraintName(int i) {
  static const char* names[] = {"track_left(+mu)", "track_left(-mu)", "track_right(+mu)", "track_right(-mu)",
                                "friction_ellipse_front", "friction_ellipse_rear", "power_drive", "power_regen"};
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
