#pragma once
// A quantity of the TRO solution as a periodic function of progress along the track (linear
// interpolation): MPC-Curv's terminal speed V_x(s_T) and its reference offset n_TRO(s).
#include <vector>

namespace codrive::planning {

class PeriodicProfile {
 public:
  PeriodicProfile() = default;
  /// s_m strictly increasing in [0, length_m), one value per sample.
  PeriodicProfile(std::vector<double> s_m, std::vector<double> values, double length_m);
  double at(double s_m) const;  ///< linear interpolation, periodic
  double length() const { return length_; }

 private:
  std::vector<double> s_, v_;
  double length_ = 0.0;
};

}  // namespace codrive::planning
