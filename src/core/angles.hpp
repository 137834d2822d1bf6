#pragma once
// Angle helpers shared by every layer (headings, Frenet heading errors).
#include <cmath>

namespace codrive::core {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kRadToDeg = 180.0 / kPi;

/// Wraps an angle into (-pi, pi].
inline double wrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad, kTwoPi);  // (-2pi, 2pi)
  if (a > kPi) a -= kTwoPi;
  if (a <= -kPi) a += kTwoPi;
  return a;
}

/// Wraps a value into [0, period).
inline double wrapPeriodic(double value, double period) {
  double v = std::fmod(value, period);
  if (v < 0.0) v += period;
  if (v >= period) v -= period;  // fmod rounding can give exactly `period`
  return v;
}

}  // namespace codrive::core
