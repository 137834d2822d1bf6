#pragma once
// What the safety layer makes of the state estimates it reads, from the estimates alone: the
// newest one's stamp (its age is judged against the safety's clock), how far each new one lies
// from where the previous one's own motion put it (a localisation jump: a car cannot move a
// metre in 25 ms beyond what its velocities say), and the estimate it trusts: the newest less
// every jump it has seen, so a stop planned after a jump goes on from where the car's own motion
// says it is, not from where the localisation jumped to.
#include "core/signals.hpp"

namespace codrive::sim {

/// x moved on by dt_s at its body velocities and yaw rate, both held (the exact arc).
VehicleState movedOn(const VehicleState& x, double dt_s);

class EstimateWatch {
 public:
  /// A jump larger than jump_m is taken out of the trusted estimate from then on.
  explicit EstimateWatch(double jump_m) : jump_m_(jump_m) {}

  /// A new finite estimate: returns its distance from the trusted one moved on to its stamp [m]
  /// (0 for the first, or one not newer than the last).
  double update(const VehicleState& estimate);
  bool has() const { return has_; }
  /// The newest estimate less the jumps seen (valid once has()).
  const VehicleState& trusted() const { return trusted_; }
  /// The trusted estimate moved on from its stamp to t_s (a stop on an estimate that stopped).
  VehicleState deadReckoned(double t_s) const { return movedOn(trusted_, t_s - trusted_.t_s); }

 private:
  double jump_m_;
  bool has_ = false;
  VehicleState trusted_{};
  double offset_x_m_ = 0.0, offset_y_m_ = 0.0;  ///< the jumps seen, taken out of every estimate
};

}  // namespace codrive::sim
