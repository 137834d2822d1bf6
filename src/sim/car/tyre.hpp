#pragma once
// Combined-slip tyre: Magic Formula per direction, normalised by load, with load sensitivity
// (friction falling with load) and a normalised-slip friction ellipse for combined slip:
//   s_x = kappa / kappa_peak, s_y = alpha / alpha_peak, s = |(s_x, s_y)|,
//   F_x = mu(F_z) F_z f_x(s kappa_peak) s_x / s,  F_y = -mu(F_z) F_z f_y(s alpha_peak) s_y / s.
// Each direction reaches its own peak when it acts alone and both share the grip when combined.
// Sign convention: slip ratio kappa = (omega R - v_long) / v_ref, slip angle alpha = direction
// of the contact patch's lateral velocity; F_x follows kappa, F_y opposes alpha.
#include "sim/car/car_params.hpp"

namespace codrive::sim {

struct TyreForces {
  double fx_n = 0.0;           ///< longitudinal, wheel frame
  double fy_n = 0.0;           ///< lateral, wheel frame
  double dfx_dkappa_n = 0.0;   ///< slope of F_x along the slip ratio (for the implicit wheel update)
};

class Tyre {
 public:
  explicit Tyre(const TyreParams& params);

  /// Forces for slip ratio kappa, slip angle alpha and load fz_n; zero for fz_n <= 0.
  TyreForces forces(double kappa_1, double alpha_rad, double fz_n) const;

  /// Friction coefficient scale mu(F_z)/mu(F_z0) from the load sensitivity (floored at 0.2).
  double loadScale(double fz_n) const;

  double peakSlipRatio() const { return kappa_peak_; }
  double peakSlipAngle_rad() const { return alpha_peak_rad_; }
  const TyreParams& params() const { return params_; }

 private:
  TyreParams params_;
  double kappa_peak_;
  double alpha_peak_rad_;
};

/// Tyre transient (relaxation length sigma): the share of the gap to the kinematic slip that the
/// transient slip closes in h_s, the exact step of d(s')/dt = (|v| + v_floor) / sigma (s - s')
/// for a slip held over the step. In (0, 1) for any speed and step: stable at standstill and
/// at any speed.
double transientSlipGain(double speed_mps, double floor_mps, double relaxation_length_m,
                         double h_s);
/// Low-speed case of the transient: share of the kinematic slip in the force slip, 1 at rest,
/// fading (cosine) to 0 at blend_speed_mps.
double kinematicSlipShare(double speed_mps, double blend_speed_mps);

/// The load-normalised Magic Formula f(s) and its derivative df/ds.
double magicFormula(const MagicFormulaParams& p, double slip);
double magicFormulaSlope(const MagicFormulaParams& p, double slip);
/// Slip where f reaches its peak D (requires 1 < C < 2).
double magicFormulaPeakSlip(const MagicFormulaParams& p);

}  // namespace codrive::sim
