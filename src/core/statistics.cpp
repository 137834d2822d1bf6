#include "core/statistics.hpp"

#include <cmath>
#include <limits>

namespace codrive::core {

double studentT975(int dof) {
  if (dof < 1) return std::numeric_limits<double>::infinity();
  // the tabulated quantiles where the expansion below is poor (3 % low at 2 degrees of freedom)
  static constexpr double kTable[30] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                                        2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                                        2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                                        2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher expansion about the normal quantile: within 0.01 % beyond 30 degrees of freedom
  const double z = kNormal975, n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4.0 * n) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n);
}

MeanInterval meanInterval95(const std::vector<double>& values) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) return m;
  for (double v : values) m.mean += v;
  m.mean /= m.n;
  if (m.n < 2) {
    m.low = -std::numeric_limits<double>::infinity();
    m.high = std::numeric_limits<double>::infinity();
    return m;
  }
  double var = 0.0;
  for (double v : values) var += (v - m.mean) * (v - m.mean);
  const double half = studentT975(m.n - 1) * std::sqrt(var / (m.n - 1) / m.n);
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

}  // namespace codrive::core
