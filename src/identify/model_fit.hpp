#pragma once
// Equation-error fit of the planning model (the paper's model (1) with the per-axle simplified
// Pacejka tyre (2)) to logged signals. Mass, l_F, l_R, wheel radius and track width are
// measured, not fitted: they come from `base`.
//
// Method (each step on every fit row with v_x above the model's dynamic speed, so the
// kinematic low-speed blend never enters; step 1 also leaves out rows whose motor force exceeds
// 75 % of the lighter axle's static load, about half its grip, as the model's lateral tyre has
// no combined slip):
//  1. Lateral and yaw force balances of (1), with the IMU's a_y = v_y' + v_x r and r' from
//     central differences of the logged r (fourth order where the samples are even):
//       m a_y          = F_yR + F_M sin(delta) + F_yF cos(delta)
//       I_z r'          = (F_M sin(delta) + F_yF cos(delta)) l_F - F_yR l_R + M_tv
//     with F_yF = -F_NF D_F sin(C_F atan(B_F alpha_F)) (rear alike), the slip angles from
//     v_x, v_y, r, delta as the model computes them, F_NF = (m g + C_l v_x^2) l_R / l. The
//     residuals (the yaw one divided by l / 2, so both are forces) are minimised over
//     theta = (B_F, C_F, D_F, B_R, C_R, D_R, C_l, I_z) by Levenberg-Marquardt, started from
//     `base`'s values (the optimum does not depend on them where the data identify it).
//     ci95 = 1.96 sigma_i of sigma^2 (J^T J)^-1 (the usual asymptotic
//     covariance; it takes the equation errors as independent, so with model mismatch it is
//     optimistic). A parameter whose ci95 half-width exceeds 50 % of its value (20 % for I_z,
//     e.g. without yaw transients) is not identified: it is held at `base`'s value, an axle's
//     B, C, D together (a curve of mixed origin describes no tyre), and the rest is refitted.
//  2. Longitudinal balance m a_x = F_M (1 + cos delta) - F_yF sin delta - C_r0 - C_d v_x^2,
//     linear in (C_r0, C_d): ordinary least squares with the fitted F_yF, on the rows where
//     the motors are idle and the car rolls straight (a coast-down: then the resistances are
//     the only force and the unmodelled wheel spin inertia does not bias them); when such rows
//     cover too small a speed range, on all straight rows.
//  C_d and C_r0 keep `base`'s values, reported not identified, when the longitudinal rows do
//  not separate them (too few straight rows or less than 3 m/s of speed range).
#include <string>
#include <vector>

#include "identify/levenberg_marquardt.hpp"
#include "identify/log_sample.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {

struct ParameterEstimate {
  std::string name;     ///< the vehicle file's key path, e.g. "tyre.front.pacejka_b_1"
  std::string unit;
  double value = 0.0;
  double ci95_half = 0.0;
  bool identified = true;  ///< false: not identifiable from the data, `base`'s value kept
  bool at_bound = false;   ///< the fit pressed it against its physical bound (e.g. C < 2)
};

struct FitResidual {
  std::string source;     ///< manoeuvre or log
  int rows = 0;           ///< rows used (the lateral and yaw RMS: those without combined slip)
  double lateral_rms_n = 0.0;
  double yaw_rms_nm = 0.0;
  double longitudinal_rms_n = 0.0;
};

struct ModelFit {
  model::VehicleParams params;   ///< `base` with the identified values
  std::vector<ParameterEstimate> parameters;
  std::vector<FitResidual> residuals;
  LmStatus lm_status = LmStatus::kNonFinite;
  int lm_iterations = 0;
};

/// Fits the planning model to the logs. Rows below the dynamic speed are skipped; a log
/// without any usable row is listed with rows = 0.
ModelFit fitPlanningModel(const std::vector<DriveLog>& logs, const model::VehicleParams& base);

/// Rows of a log the fit can use: v_x above the dynamic-model speed, neighbours for r'.
bool usableRow(const DriveLog& log, std::size_t i);

/// r' at row i by central differences (fourth order on even samples, else second order;
/// one-sided at the ends).
double yawAcceleration(const DriveLog& log, std::size_t i);

}  // namespace codrive::identify
