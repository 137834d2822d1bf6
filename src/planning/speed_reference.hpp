#pragma once
// The TRO speed profile as a periodic function of progress along the racing line: MPC-Curv's
// terminal constraint v_x,T <= V_x(s_T).
#include <vector>

namespace codrive::planning {

class SpeedReference {
 public:
  SpeedReference() = default;
  /// s_m strictly increasing in [0, length_m), one speed per sample.
  SpeedReference(std::vector<double> s_m, std::vector<double> v_mps, double length_m);
  double at(double s_m) const;  ///< linear interpolation, periodic
  double length() const { return length_; }

 private:
  std::vector<double> s_, v_;
  double length_ = 0.0;
};

}  // namespace codrive::planning
