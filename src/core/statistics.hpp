#pragma once
// Small-sample statistics shared by the fit's intervals and the studies' paired comparisons.
#include <vector>

namespace codrive::core {

inline constexpr double kNormal975 = 1.959963984540054;  ///< the normal distribution's 0.975 quantile

/// Student's t quantile of 0.975 for `dof` degrees of freedom (1.96 for many; inf below 1).
double studentT975(int dof);

/// A sample mean with its two-sided 95 % interval (Student's t on the sample's spread).
struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double low = 0.0, high = 0.0;  ///< +-inf for fewer than two values
};
/// Empty input: n = 0, every field 0.
MeanInterval meanInterval95(const std::vector<double>& values);

}  // namespace codrive::core
