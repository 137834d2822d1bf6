#include "sim/car/tyre.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

double phase(const MagicFormulaParams& p, double slip) {
  const double bs = p.b_1 * slip;
  return bs - p.e_1 * (bs - std::atan(bs));
}

}  // namespace

double transientSlipGain(double speed_mps, double floor_mps, double relaxation_length_m,
                         double h_s) {
  return -std::expm1(-(std::abs(speed_mps) + floor_mps) * h_s / relaxation_length_m);
}

double kinematicSlipShare(double speed_mps, double blend_speed_mps) {
  const double v = std::abs(speed_mps);
  if (v >= blend_speed_mps) return 0.0;
  return 0.5 * (1.0 + std::cos(2.0 * kHalfPi * v / blend_speed_mps));
}

double magicFormula(const MagicFormulaParams& p, double slip) {
  return p.d_1 * std::sin(p.c_1 * std::atan(phase(p, slip)));
}

double magicFormulaSlope(const MagicFormulaParams& p, double slip) {
  const double bs = p.b_1 * slip;
  const double phi = phase(p, slip);
  const double dphi = p.b_1 - p.e_1 * (p.b_1 - p.b_1 / (1.0 + bs * bs));
  return p.d_1 * std::cos(p.c_1 * std::atan(phi)) * p.c_1 / (1.0 + phi * phi) * dphi;
}

double magicFormulaPeakSlip(const MagicFormulaParams& p) {
  // The peak is where C atan(phi) = pi/2; phi(s) is increasing for E < 1, so bisect.
  const double phi_peak = std::tan(kHalfPi / p.c_1);
  double lo = 0.0;
  double hi = 1.0;
  while (phase(p, hi) < phi_peak && hi < 1e6) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (phase(p, mid) < phi_peak ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Tyre::Tyre(const TyreParams& params)
    : params_(params),
      kappa_peak_(magicFormulaPeakSlip(params.longitudinal)),
      alpha_peak_rad_(magicFormulaPeakSlip(params.lateral)) {}

double Tyre::loadScale(double fz_n) const {
  const double dfz = (fz_n - params_.nominal_load_n) / params_.nominal_load_n;
  return std::max(1.0 + params_.load_sensitivity_1 * dfz, 0.2);
}

TyreForces Tyre::forces(double kappa_1, double alpha_rad, double fz_n) const {
  TyreForces out;
  if (!(fz_n > 0.0)) return out;
  const double scale_n = loadScale(fz_n) * fz_n;
  const double sx = kappa_1 / kappa_peak_;
  const double sy = alpha_rad / alpha_peak_rad_;
  const double s = std::hypot(sx, sy);
  if (s < 1e-12) {
    // Limit at zero slip: no force, the initial slope along kappa.
    out.dfx_dkappa_n = scale_n * magicFormulaSlope(params_.longitudinal, 0.0);
    return out;
  }
  const double fx_pure = magicFormula(params_.longitudinal, s * kappa_peak_);
  const double fy_pure = magicFormula(params_.lateral, s * alpha_peak_rad_);
  out.fx_n = scale_n * fx_pure * sx / s;
  out.fy_n = -scale_n * fy_pure * sy / s;
  // d/dkappa of f_x(s kappa_p) s_x / s, with ds/dkappa = s_x / (s kappa_p).
  const double dfx_ds = magicFormulaSlope(params_.longitudinal, s * kappa_peak_) * kappa_peak_;
  const double ratio = fx_pure / s;                      // f / s
  const double dratio_ds = (dfx_ds - ratio) / s;         // d(f/s)/ds
  out.dfx_dkappa_n = scale_n * (ratio + sx * dratio_ds * sx / s) / kappa_peak_;
  return out;
}

}  // namespace codrive::sim
