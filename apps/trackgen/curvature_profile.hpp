#pragma once
// A closed centre line described by its curvature: straights, and turns made of a clothoid in,
// a constant-radius arc and a clothoid out, so curvature is continuous.
#include <Eigen/Core>

#include <vector>

namespace codrive::trackgen {

/// Curvature ramps linearly from kappa_begin to kappa_end over length_m.
struct CurvaturePiece {
  double length_m;
  double kappa_begin_radpm;
  double kappa_end_radpm;
};

class CurvatureProfile {
 public:
  void straight(double length_m);
  /// Turn by angle_rad (> 0 left, < 0 right) on radius_m, entered and left on clothoids of
  /// clothoid_m each (the arc takes the rest of the angle).
  void turn(double angle_rad, double radius_m, double clothoid_m);

  double length() const;
  /// Integrates from (0, 0) heading +x; returns points every ~spacing_m (the last point is
  /// where the profile ends, not repeated) and the end pose in `end` / `end_heading_rad`.
  std::vector<Eigen::Vector2d> sample(double spacing_m, Eigen::Vector2d* end = nullptr,
                                      double* end_heading_rad = nullptr) const;
  /// Smallest radius of curvature [m].
  double minRadius() const;

  std::vector<CurvaturePiece>& pieces() { return pieces_; }

 private:
  std::vector<CurvaturePiece> pieces_;
};

}  // namespace codrive::trackgen
