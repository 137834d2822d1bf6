#include "planning/raceline.hpp"

#include <cmath>

namespace codrive::planning {

namespace {
double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }
}  // namespace

PathSamples samplePath(const track::ReferencePath& path, double ds_m) {
  PathSamples p;
  p.length_m = path.length();
  const int n = std::max(8, static_cast<int>(std::lround(p.length_m / ds_m)));
  p.ds_m = p.length_m / n;
  for (int k = 0; k < n; ++k) {
    const double s = k * p.ds_m;
    p.s_m.push_back(s);
    p.kappa_radpm.push_back(path.curvature(s));
    p.width_left_m.push_back(path.widthLeft(s));
    p.width_right_m.push_back(path.widthRight(s));
  }
  return p;
}

Raceline makeRaceline(const TroResult& tro, const track::ReferencePath& centre) {
  namespace X = model::X;
  Raceline r;
  const int n = static_cast<int>(tro.x.size());
  r.x = tro.x;
  r.u = tro.u;
  r.t_s = tro.t_s;
  r.lap_time_s = tro.lap_time_s;
  for (int k = 0; k < n; ++k) {
    const double s = tro.path.s_m[k];
    const model::State& x = tro.x[k];
    const Eigen::Vector2d p = centre.toCartesian(s, x(X::kN));
    r.s_m.push_back(s);
    r.x_m.push_back(p.x());
    r.y_m.push_back(p.y());
    r.psi_rad.push_back(wrapAngle(centre.heading(s) + x(X::kMu)));
    r.course_rad.push_back(wrapAngle(r.psi_rad.back() + std::atan2(x(X::kVy), x(X::kVx))));
    r.speed_mps.push_back(std::hypot(x(X::kVx), x(X::kVy)));
    r.width_left_m.push_back(tro.path.width_left_m[k] - x(X::kN));
    r.width_right_m.push_back(tro.path.width_right_m[k] + x(X::kN));
  }
  r.arc_m.assign(n, 0.0);
  for (int k = 1; k <= n; ++k) {
    const int i = k % n, j = k - 1;
    const double d = std::hypot(r.x_m[i] - r.x_m[j], r.y_m[i] - r.y_m[j]);
    if (k < n) r.arc_m[k] = r.arc_m[j] + d;
    else r.length_m = r.arc_m[j] + d;
  }
  r.kappa_radpm.resize(n);
  r.ax_mps2.resize(n);
  for (int k = 0; k < n; ++k) {
    const int kp = (k + 1) % n, km = (k + n - 1) % n;
    double dsig = r.arc_m[kp] - r.arc_m[km];
    if (dsig <= 0.0) dsig += r.length_m;
    r.kappa_radpm[k] = wrapAngle(r.course_rad[kp] - r.course_rad[km]) / dsig;
    double dt = tro.t_s[kp] - tro.t_s[k];
    if (dt <= 0.0) dt += tro.lap_time_s;
    r.ax_mps2[k] = (r.speed_mps[kp] - r.speed_mps[k]) / dt;
  }
  return r;
}

track::ReferencePath racelinePath(const Raceline& line, const std::string& name) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < line.size(); ++k) pts.emplace_back(line.x_m[k], line.y_m[k]);
  std::vector<double> wl = line.width_left_m, wr = line.width_right_m;
  // The frame is valid only where 1 - n kappa > 0: on the inner side of a tight turn of the
  // line, the room beyond its centre of curvature is unusable anyway.
  for (int k = 0; k < line.size(); ++k) {
    const double kappa = line.kappa_radpm[k];
    if (kappa > 1e-6) wl[k] = std::min(wl[k], 0.8 / kappa);
    if (kappa < -1e-6) wr[k] = std::min(wr[k], 0.8 / -kappa);
  }
  track::TrackOptions opt;
  opt.smoothing = 2.0;  // removes the stage-to-stage ripple of the Euler solution only
  return track::makeReferencePath(std::move(pts), std::move(wl), std::move(wr), name, opt);
}

}  // namespace codrive::planning
