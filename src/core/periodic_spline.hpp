#pragma once
// Periodic cubic spline (C2) on arbitrary knots, interpolating or smoothing.
//
// The smoothing spline minimises  sum_i w_i (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt
// over one period (Reinsch's formulation with cyclic boundary conditions). With the default
// weights (each knot's share of the period, (h_{i-1} + h_i) / 2) the first sum approximates
// integral (y - f)^2 dt, so the fit acts as a low-pass filter with gain 1 / (1 + lambda w^4) at
// angular frequency w: a wavelength L_c = 2 pi lambda^(1/4) is halved, shorter ones vanish.
// lambda = 0 interpolates.
#include <cstddef>
#include <vector>

namespace codrive::core {

class PeriodicSpline {
 public:
  /// Value and the first three derivatives at one parameter.
  struct Sample {
    double f = 0.0;
    double df = 0.0;
    double d2f = 0.0;
    double d3f = 0.0;
  };
  /// A parameter resolved to its segment (knot index) and offset from that knot, so several
  /// splines on the same knots can be evaluated with one lookup.
  struct Location {
    std::size_t segment = 0;
    double u = 0.0;
  };

  PeriodicSpline() = default;

  /// Interpolates values y_i at knots t_i (strictly increasing, t_{n-1} < t_0 + period, n >= 3).
  /// Throws std::invalid_argument on malformed arguments.
  static PeriodicSpline interpolate(const std::vector<double>& knots,
                                    const std::vector<double>& values, double period);
  /// Smoothing spline (see the file comment). `weights` empty = quadrature weights.
  static PeriodicSpline smooth(const std::vector<double>& knots, const std::vector<double>& values,
                               double period, double lambda,
                               const std::vector<double>& weights = {});
  /// lambda for a cut-off wavelength (half gain) under the default weights.
  static double lambdaForWavelength(double wavelength);

  bool empty() const { return t_.empty(); }
  std::size_t size() const { return t_.size(); }
  double period() const { return period_; }
  const std::vector<double>& knots() const { return t_; }
  /// Fitted value at knot i (equals the input value when interpolating).
  double knotValue(std::size_t i) const { return a_[i]; }

  Location locate(double t) const;
  Sample evaluate(const Location& loc) const;
  Sample evaluate(double t) const { return evaluate(locate(t)); }
  double value(double t) const;
  double derivative(double t) const { return evaluate(t).df; }
  double secondDerivative(double t) const { return evaluate(t).d2f; }

 private:
  std::vector<double> t_;                // knots, t_[0] .. t_[n-1] within one period
  std::vector<double> a_, b_, c_, d_;    // f = a + b u + c u^2 + d u^3 on segment i
  double period_ = 0.0;
  double segments_per_unit_ = 0.0;       // n / period, for the O(1) segment guess
};

}  // namespace codrive::core
