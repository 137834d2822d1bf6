#pragma once
// The stretches of the logs that the output-error fit simulates, and the planning model's
// prediction over one of them. Free of I/O.
//  - The measured signals stand at their stamps; the commanded F_M and M_tv are taken at the
//    same instants, linear between the clock times they were sent at.
//  - A log is split where its samples stop (a gap of more than 2.5 median sample intervals):
//    no prediction runs across a stretch nobody recorded.
//  - The model's inputs v_x and delta are smoothed by a local quadratic fit over +-50 ms (a
//    Savitzky-Golay filter: zero phase, so it adds no lag; +-50 ms passes the few hertz a
//    steering actuator moves at and takes two thirds of the white noise off) to take the sensors' white noise off the inputs; the
//    outputs the model is compared with (r, v_y, a_y) are left as measured.
//  - Logs sampled faster than 250 Hz are thinned to about 200 Hz after the smoothing: the
//    planning model's dynamics are far slower, and the fit's cost grows with the samples.
//  - The prediction integrates v_y and r (RK4, steps of at most 5 ms) with v_x, delta and F_M
//    linear between samples and M_tv their mean, as the closed loop's signals are; its a_y is
//    the model's lateral force over the mass (what an IMU at the CoG measures).
#include <vector>

#include "identify/log_sample.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {

struct Segment {
  int log = 0;  ///< index of the DriveLog it comes from
  LogChannels channels;
  std::vector<double> t_s, vx_mps, vy_mps, r_radps, ax_mps2, ay_mps2, delta_rad, fm_n, mtv_nm;
  int size() const { return static_cast<int>(t_s.size()); }
};

std::vector<Segment> fitSegments(const std::vector<DriveLog>& logs);

/// Rows [begin, end) of one segment.
struct Window {
  int segment = 0;
  int begin = 0, end = 0;
};

/// The planning model's lateral tyre has no combined slip: rows whose motor force exceeds 75 %
/// of the lighter axle's static load (about half its grip at mu 1.5; launches, hard braking) are
/// left out of the lateral fit. Uses only measured figures (mass, axle distances).
bool combinedSlip(const model::VehicleParams& measured, double fm_n);

/// Windows of about window_s (at least half of it) over the runs of rows the lateral fit can
/// use: v_x above the dynamic model's speed, no combined slip, and lateral excitation (|v_x r|
/// above 1 m/s^2 on average over the window).
std::vector<Window> lateralWindows(const std::vector<Segment>& segments, const model::VehicleParams& measured,
                                   double window_s);

/// Runs of usable rows, whole (the held-back validation predicts each in one piece).
std::vector<Window> usableRuns(const std::vector<Segment>& segments, const model::VehicleParams& measured);

struct WindowPrediction {
  std::vector<double> vy_mps, r_radps, ay_mps2;  ///< at the window's rows
  bool finite = true;
};

/// Predicts rows [w.begin, w.end) of `s` from v_y0, r0 at w.begin.
void predictWindow(const model::VehicleParams& p, const Segment& s, const Window& w, double vy0_mps, double r0_radps,
                   WindowPrediction& out);

/// The dynamic model's lowest speed with a margin: rows slower than this are not fitted.
inline constexpr double kFitSpeedMin_mps = 3.5;

}  // namespace codrive::identify
