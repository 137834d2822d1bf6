#include "loop/lap_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

double bodyExcess_m(const track::ReferencePath& track, double s, double n, double mu, double margin, double lc,
                    double wc) {
  // body corners: the heading-dependent extent of the paper's constraint (3)
  const double reach = lc * std::abs(std::sin(mu)) + wc * std::abs(std::cos(mu));
  const double left = n + reach - (track.widthLeft(s) + margin);
  const double right = -n + reach - (track.widthRight(s) + margin);
  return std::max({0.0, left, right});
}

LapMonitor::LapMonitor(const track::ReferencePath& track, double edge_margin_m, double corner_length_m,
                       double corner_width_m)
    : track_(track), margin_(edge_margin_m), lc_(corner_length_m), wc_(corner_width_m) {}

bool LapMonitor::update(double t_s, double x_m, double y_m, double psi_rad) {
  const double s_prev = s_;
  const track::FrenetPose f = started_ ? track_.project(x_m, y_m, psi_rad, s_) : track_.project(x_m, y_m, psi_rad);
  s_ = f.s_m;
  n_ = f.n_m;
  mu_ = f.mu_rad;
  excess_ = bodyExcess_m(track_, s_, n_, mu_, margin_, lc_, wc_);
  max_excess_lap_ = std::max(max_excess_lap_, excess_);
  max_excess_all_ = std::max(max_excess_all_, excess_);
  if (!started_) {
    started_ = true;
    lap_start_t_ = t_s;
    return false;
  }
  // A step of more than a few metres is the projection hopping onto a neighbouring leg of the
  // track (the car is off its own): it is no progress.
  const double ds = track_.deltaS(s_prev, s_);
  if (std::abs(ds) < 5.0) travelled_m_ += ds;
  const double half = 0.5 * track_.length();
  // wrapped forwards over s = 0, after most of a lap (a start just behind the line is no lap)
  if (s_prev > half && s_ < half && s_prev - s_ > half && travelled_m_ > half) {
    LapRecord rec;
    rec.lap = lap_index_ + 1;
    rec.time_s = t_s - lap_start_t_;
    rec.max_abs_n_excess_m = max_excess_lap_;
    rec.left_track = max_excess_lap_ > 0.0;
    laps_.push_back(rec);
    ++lap_index_;
    lap_start_t_ = t_s;
    max_excess_lap_ = excess_;
    travelled_m_ = 0.0;
    return true;
  }
  return false;
}

}  // namespace codrive::sim
