#pragma once
// The plans the safety layer passed on, kept for a while: what the car was planned to do, to
// judge what it does. Each plan replans from the estimate, so a car that cannot follow its
// plans (a stuck steering rack, a sudden loss of grip) shows against a plan made some time ago,
// not against the newest, which starts where the car already is. Fixed capacity, filled once:
// adding a plan does not allocate after the first round of slots.
#include <cstddef>
#include <vector>

#include "loop/messages.hpp"

namespace codrive::sim {

/// The car's estimated pose against a plan's pose for the estimate's stamp (centre-line frame).
struct PlanOffset {
  bool valid = false;  ///< a plan old enough that covers the stamp
  double n_m = 0.0;    ///< estimate's n minus the plan's
  double mu_rad = 0.0; ///< estimate's mu minus the plan's, wrapped to (-pi, pi]
};

class PlanHistory {
 public:
  explicit PlanHistory(std::size_t capacity = 64) : slots_(capacity) {}

  void add(const PlanMessage& plan);
  /// The estimate (its stamp and pose) against the plans made from made_from_s to made_by_s, at
  /// the stamp on each plan's own time axis: the smallest offsets in n and in mu of any of them
  /// (plans of a loose solver may differ from tick to tick; a car that follows one of them is
  /// not off its plans). Not valid when no kept plan made then covers the stamp.
  PlanOffset offset(double made_from_s, double made_by_s, double stamp_s, double n_m, double mu_rad) const;

 private:
  struct Slot {
    double made_s = 0.0;
    std::vector<double> t_s, n_m, mu_rad;  ///< per stage
  };
  std::vector<Slot> slots_;
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace codrive::sim
