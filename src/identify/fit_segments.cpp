#include "identify/fit_segments.hpp"

#include <algorithm>
#include <cmath>

#include "model/bicycle_model.hpp"
#include "model/rk4.hpp"

namespace codrive::identify {
namespace {

namespace X = model::X;
namespace U = model::U;

constexpr double kGapFactor = 2.5;
constexpr double kSmoothingHalfWidth_s = 0.05;
constexpr double kThinAbove_hz = 250.0;
constexpr double kThinTo_s = 0.005;
constexpr double kMaxStep_s = 0.005;
constexpr double kCombinedSlipShare = 0.75;
constexpr double kLateralExcitation_mps2 = 1.0;
constexpr int kMinSegmentRows = 10;

double medianInterval(const std::vector<LogSample>& rows) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < rows.size(); ++i) dt.push_back(rows[i].t_s - rows[i - 1].t_s);
  if (dt.empty()) return 0.0;
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

/// Quadratic Savitzky-Golay smoothing with half-width k (2k + 1 points), shrunk to the points
/// available at the ends.
std::vector<double> smooth(const std::vector<double>& v, int k) {
  const int n = static_cast<int>(v.size());
  std::vector<double> out(v);
  for (int i = 0; i < n; ++i) {
    const int h = std::min({k, i, n - 1 - i});
    if (h < 2) continue;  // three points fit a parabola exactly: nothing to smooth
    const double hh = h;
    const double denominator = (4.0 * hh * hh - 1.0) * (2.0 * hh + 3.0);
    double sum = 0.0;
    for (int j = -h; j <= h; ++j) sum += 3.0 * (3.0 * hh * hh + 3.0 * hh - 1.0 - 5.0 * j * j) * v[i + j];
    out[i] = sum / denominator;
  }
  return out;
}

/// A command (F_M or M_tv) at time t: linear between the rows' clock times, where it was sent.
double commandAt(const std::vector<LogSample>& rows, std::size_t i, double t, double LogSample::*field) {
  std::size_t j = i;
  while (j > 0 && rows[j].clock_s > t) --j;
  while (j + 1 < rows.size() && rows[j + 1].clock_s <= t) ++j;
  if (rows[j].clock_s > t || j + 1 >= rows.size()) return rows[j].*field;
  const double w = (t - rows[j].clock_s) / (rows[j + 1].clock_s - rows[j].clock_s);
  return rows[j].*field + w * (rows[j + 1].*field - rows[j].*field);
}

Segment segmentOf(const DriveLog& log, int log_index, std::size_t a, std::size_t b, double dt) {
  Segment s;
  s.log = log_index;
  s.channels = log.channels;
  for (std::size_t i = a; i < b; ++i) {
    const LogSample& r = log.rows[i];
    s.t_s.push_back(r.t_s);
    s.vx_mps.push_back(r.vx_mps);
    s.vy_mps.push_back(r.vy_mps);
    s.r_radps.push_back(r.r_radps);
    s.ax_mps2.push_back(r.ax_mps2);
    s.ay_mps2.push_back(r.ay_mps2);
    s.delta_rad.push_back(r.delta_rad);
    // the commands as they stood when the measurement was taken
    s.fm_n.push_back(commandAt(log.rows, i, r.t_s, &LogSample::fm_n));
    s.mtv_nm.push_back(commandAt(log.rows, i, r.t_s, &LogSample::mtv_nm));
  }
  const int k = dt > 0.0 ? std::clamp(static_cast<int>(std::lround(kSmoothingHalfWidth_s / dt)), 1, 30) : 1;
  s.vx_mps = smooth(s.vx_mps, k);
  s.delta_rad = smooth(s.delta_rad, k);
  if (dt > 0.0 && dt < 1.0 / kThinAbove_hz) {
    const std::size_t every = static_cast<std::size_t>(std::max(1L, std::lround(kThinTo_s / dt)));
    for (std::vector<double>* v : {&s.t_s, &s.vx_mps, &s.vy_mps, &s.r_radps, &s.ax_mps2, &s.ay_mps2, &s.delta_rad,
                                   &s.fm_n, &s.mtv_nm}) {
      std::vector<double> thin;
      for (std::size_t i = 0; i < v->size(); i += every) thin.push_back((*v)[i]);
      *v = std::move(thin);
    }
  }
  return s;
}

bool usable(const Segment& s, int i, const model::VehicleParams& measured) {
  return s.vx_mps[i] > kFitSpeedMin_mps && !combinedSlip(measured, s.fm_n[i]) && std::isfinite(s.r_radps[i]);
}

}  // namespace

bool combinedSlip(const model::VehicleParams& measured, double fm_n) {
  const double static_load_n = measured.mass_kg * model::VehicleParams::kGravity_mps2 *
                               std::min(measured.lf_m, measured.lr_m) / measured.wheelbase_m();
  return std::abs(fm_n) > kCombinedSlipShare * static_load_n;
}

std::vector<Segment> fitSegments(const std::vector<DriveLog>& logs) {
  std::vector<Segment> out;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const std::vector<LogSample>& rows = logs[k].rows;
    const double dt = medianInterval(rows);
    std::size_t start = 0;
    for (std::size_t i = 1; i <= rows.size(); ++i) {
      const bool gap = i == rows.size() || rows[i].t_s - rows[i - 1].t_s > kGapFactor * dt;
      if (!gap) continue;
      if (i - start >= static_cast<std::size_t>(kMinSegmentRows))
        out.push_back(segmentOf(logs[k], static_cast<int>(k), start, i, dt));
      start = i;
    }
  }
  return out;
}

std::vector<Window> usableRuns(const std::vector<Segment>& segments, const model::VehicleParams& measured) {
  std::vector<Window> runs;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    int i = 0;
    while (i < s.size()) {
      while (i < s.size() && !usable(s, i, measured)) ++i;
      const int begin = i;
      while (i < s.size() && usable(s, i, measured)) ++i;
      if (i - begin >= kMinSegmentRows) runs.push_back({static_cast<int>(k), begin, i});
    }
  }
  return runs;
}

std::vector<Window> lateralWindows(const std::vector<Segment>& segments, const model::VehicleParams& measured,
                                   double window_s) {
  std::vector<Window> windows;
  for (const Window& run : usableRuns(segments, measured)) {
    const Segment& s = segments[run.segment];
    const double length_s = s.t_s[run.end - 1] - s.t_s[run.begin];
    const int pieces = static_cast<int>(std::floor(length_s / window_s + 0.5));
    if (pieces < 1) continue;
    for (int p = 0; p < pieces; ++p) {
      const int begin = run.begin + (run.end - run.begin) * p / pieces;
      const int end = run.begin + (run.end - run.begin) * (p + 1) / pieces;
      // excited: the window turns (|v_x r| on average above 1 m/s^2; r and v_x are the
      // quietest signals, an a_y threshold would pass straight windows on IMU noise alone)
      double turning = 0.0;
      for (int i = begin; i < end; ++i) turning += std::abs(s.vx_mps[i] * s.r_radps[i]);
      const bool excited = turning > kLateralExcitation_mps2 * (end - begin);
      if (excited && end - begin >= kMinSegmentRows) windows.push_back({run.segment, begin, end});
    }
  }
  return windows;
}

void predictWindow(const model::VehicleParams& p, const Segment& s, const Window& w, double vy0_mps, double r0_radps,
                   WindowPrediction& out) {
  const int n = w.end - w.begin;
  out.vy_mps.resize(n);
  out.r_radps.resize(n);
  out.ay_mps2.resize(n);
  out.finite = true;
  model::State x = model::State::Zero();
  model::Input u = model::Input::Zero();
  // v_y', r' at a fraction tau of the interval from row i
  const auto derivative = [&](int i, double tau, double vy, double r, double& dvy, double& dr) {
    const int j = std::min(i + 1, s.size() - 1);
    x(X::kVx) = s.vx_mps[i] + tau * (s.vx_mps[j] - s.vx_mps[i]);
    x(X::kFm) = s.fm_n[i] + tau * (s.fm_n[j] - s.fm_n[i]);
    x(X::kDelta) = s.delta_rad[i] + tau * (s.delta_rad[j] - s.delta_rad[i]);
    x(X::kVy) = vy;
    x(X::kR) = r;
    const model::State d = model::timeDerivative<double>(p, x, u, 0.0);
    dvy = d(X::kVy);
    dr = d(X::kR);
  };
  double vy = vy0_mps, r = r0_radps;
  for (int k = 0; k < n; ++k) {
    const int i = w.begin + k;
    if (k > 0) {
      const int a = i - 1;
      const double dt = s.t_s[i] - s.t_s[a];
      const int steps = std::max(1, static_cast<int>(std::ceil(dt / kMaxStep_s - 1e-9)));
      const double h = dt / steps;
      u(U::kMtv) = 0.5 * (s.mtv_nm[a] + s.mtv_nm[i]);
      u(U::kDFm) = (s.fm_n[i] - s.fm_n[a]) / dt;
      u(U::kDDelta) = (s.delta_rad[i] - s.delta_rad[a]) / dt;
      for (int m = 0; m < steps; ++m) {
        // the rows' v_x, F_M and delta interpolated to each stage's place in the interval
        const auto rate = [&](double c, const Eigen::Vector2d& y) {
          Eigen::Vector2d d;
          derivative(a, (m + c) / steps, y(0), y(1), d(0), d(1));
          return d;
        };
        const Eigen::Vector2d y = model::rk4Stages(rate, Eigen::Vector2d(vy, r), h);
        vy = y(0);
        r = y(1);
      }
    }
    if (!std::isfinite(vy) || !std::isfinite(r) || std::abs(vy) > 1e3 || std::abs(r) > 1e3) {
      out.finite = false;
      return;
    }
    double dvy = 0.0, dr = 0.0;
    u(U::kMtv) = s.mtv_nm[i];
    derivative(i, 0.0, vy, r, dvy, dr);
    out.vy_mps[k] = vy;
    out.r_radps[k] = r;
    out.ay_mps2[k] = dvy + s.vx_mps[i] * r;  // specific force: v_y' + v_x r
  }
}

}  // namespace codrive::identify
