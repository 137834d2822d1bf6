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

}  // namespace codrive::planning
