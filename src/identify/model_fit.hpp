#pragma once
// Output-error fit of the planning model (the paper's model (1) with the per-axle simplified
// Pacejka tyre (2)) to what a car logs: its state estimate, IMU and the torques it commanded.
// Mass, l_F, l_R, wheel radius and track width are measured (weighed), not fitted: they come
// from `base`. Nothing noisy is differentiated.
//
//  1. Tyres, lift and yaw inertia, theta = (B_F, C_F, D_F, B_R, C_R, D_R, C_l, I_z): multiple
//     shooting over windows of about 0.5 s (fit_segments.hpp). Each window's planning-model
//     prediction of r, a_y and v_y (driven by the logged v_x, delta, F_M, M_tv) is compared with
//     the logged r, a_y and v_y; each window has its own free initial v_y, r and a constant v_y
//     offset (an estimator's v_y bias wanders over seconds, slower than a window). Residuals are
//     scaled per signal by their robust spread (1.4826 median absolute deviation) and weighted
//     by Huber's function (k = 1.345), re-estimated twice (iteratively reweighted), so an
//     outlier or a glitch counts little. Solved by block Levenberg-Marquardt
//     (block_least_squares.hpp).
//  2. Longitudinal balance m a_x = F_M (1 + cos delta) - F_yF sin delta - C_r0 - C_d v_x^2 on
//     the rows where the motors are idle and the car rolls straight (a coast-down), linear in
//     (C_r0, C_d): Huber-weighted least squares; their ci95 also holds the effect of the v_x
//     estimate's systematic error (FitSettings::vx_systematic_mps, vx_lag_systematic_s).
//  ci95: from the per-window (per 0.5 s for the resistances) cluster-robust covariance, with Student's t for the number of
//  windows: honest when noise, bias or mismatch make the residuals within a window correlated.
//  A parameter whose ci95 half-width exceeds FitSettings::max_relative_ci95 of its value is
//  not identified: it keeps `base`'s value (an axle's B, C, D together: a curve of mixed
//  origin describes no tyre) and the rest is refitted. A log without the signals a parameter
//  needs leaves it not identified with the reason.
#include <string>
#include <vector>

#include "identify/levenberg_marquardt.hpp"
#include "identify/log_sample.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {

struct FitSettings {
  double window_s = 0.5;            ///< multiple-shooting window length
  double max_relative_ci95 = 0.10;  ///< a wider interval than this share of the value: not identified
  double huber_k = 1.345;           ///< in robust standard deviations
  int reweighting_passes = 3;       ///< fits with re-estimated scales and weights
  /// The v_x estimate's systematic errors as the team states them for its estimator (1 sigma):
  /// they widen the intervals of drag and rolling resistance, which they shift alike on every
  /// row of a coast-down. An offset (wheel-radius and optical-sensor scale, slowly drifting
  /// biases: 0.1 m/s), and a lag.
  double vx_systematic_mps = 0.1;
  double vx_lag_systematic_s = 0.05;  ///< and its lag (1 sigma): fused estimates lag by 0 to 100 ms
  int threads = 1;
};

struct ParameterEstimate {
  std::string name;     ///< the vehicle file's key path, e.g. "tyre.front.pacejka_b_1"
  std::string unit;
  double value = 0.0;
  double ci95_half = 0.0;
  bool identified = true;  ///< false: not identifiable from the data, `base`'s value kept
  bool at_bound = false;   ///< the fit pressed it against its physical bound (e.g. C < 2)
  std::string reason;      ///< why not identified
};

struct FitResidual {
  std::string source;       ///< manoeuvre or log
  int lateral_rows = 0;     ///< rows in the lateral fit's windows
  int longitudinal_rows = 0;
  double r_rms_radps = 0.0;     ///< prediction errors in the windows
  double ay_rms_mps2 = 0.0;
  double vy_rms_mps = 0.0;      ///< after each window's v_y offset
  double longitudinal_rms_n = 0.0;
};

struct ModelFit {
  model::VehicleParams params;   ///< `base` with the identified values
  std::vector<ParameterEstimate> parameters;
  std::vector<FitResidual> residuals;
  LmStatus lm_status = LmStatus::kNonFinite;
  int lm_iterations = 0;
  int windows = 0;
  double r_scale_radps = 0.0, ay_scale_mps2 = 0.0, vy_scale_mps = 0.0;  ///< robust residual spreads
  bool ok() const { return lm_status == LmStatus::kConverged || lm_status == LmStatus::kMaxIterations; }
};

/// Fits the planning model to the logs.
ModelFit fitPlanningModel(const std::vector<DriveLog>& logs, const model::VehicleParams& base,
                          const FitSettings& settings = {});


}  // namespace codrive::identify
