#include "curvature_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace codrive::trackgen {

void CurvatureProfile::straight(double length_m) { pieces_.push_back({length_m, 0.0, 0.0}); }

void CurvatureProfile::turn(double angle_rad, double radius_m, double clothoid_m) {
  const double kappa = std::copysign(1.0 / radius_m, angle_rad);
  const double arc_angle = std::abs(angle_rad) - clothoid_m / radius_m;  // clothoids turn half each
  if (arc_angle < 0.0) throw std::invalid_argument("turn: clothoids longer than the turn");
  pieces_.push_back({clothoid_m, 0.0, kappa});
  pieces_.push_back({arc_angle * radius_m, kappa, kappa});
  pieces_.push_back({clothoid_m, kappa, 0.0});
}

double CurvatureProfile::length() const {
  double l = 0.0;
  for (const auto& p : pieces_) l += p.length_m;
  return l;
}

double CurvatureProfile::minRadius() const {
  double kmax = 0.0;
  for (const auto& p : pieces_)
    kmax = std::max({kmax, std::abs(p.kappa_begin_radpm), std::abs(p.kappa_end_radpm)});
  return kmax > 0.0 ? 1.0 / kmax : INFINITY;
}

std::vector<Eigen::Vector2d> CurvatureProfile::sample(double spacing_m, Eigen::Vector2d* end,
                                                      double* end_heading_rad) const {
  // Fine steps with the exact (quadratic) heading at each step's midpoint: the position error
  // is far below a millimetre over a lap.
  constexpr double kStep_m = 1e-3;
  const double total = length();
  const auto count = static_cast<std::size_t>(std::max(4.0, std::round(total / spacing_m)));
  const double spacing = total / static_cast<double>(count);
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double psi = 0.0, s = 0.0;
  std::size_t next = 0;
  for (const auto& piece : pieces_) {
    const double dk = piece.length_m > 0.0
                          ? (piece.kappa_end_radpm - piece.kappa_begin_radpm) / piece.length_m
                          : 0.0;
    double u = 0.0;
    while (u < piece.length_m) {
      if (next < count && std::abs(s - next * spacing) < 1e-9) {
        points.push_back(p);
        ++next;
      }
      double step = std::min(kStep_m, piece.length_m - u);
      if (next < count) {  // land exactly on the next sample
        const double to_sample = next * spacing - s;
        if (to_sample > 1e-9 && to_sample < step) step = to_sample;
      }
      const double um = u + 0.5 * step;
      const double psi_mid = psi + piece.kappa_begin_radpm * (um - u) + 0.5 * dk * (um * um - u * u);
      p += step * Eigen::Vector2d(std::cos(psi_mid), std::sin(psi_mid));
      psi += piece.kappa_begin_radpm * step + 0.5 * dk * ((u + step) * (u + step) - u * u);
      u += step;
      s += step;
    }
  }
  if (end) *end = p;
  if (end_heading_rad) *end_heading_rad = psi;
  return points;
}

}  // namespace codrive::trackgen
