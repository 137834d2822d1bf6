#pragma once
// The end of a run after a safe stop: once the safety layer has taken over and the car has
// stood (true speed below standstill_mps) for settle_s, nothing more happens, so the run ends.
#include <cmath>
#include <string>

#include "loop/executor.hpp"
#include "loop/link.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class SafeStopObserver final : public Observer {
 public:
  SafeStopObserver(const Link<TargetsMessage>& targets, const Link<PlantReport>& truth, double standstill_mps = 0.05,
                   double settle_s = 1.0)
      : targets_(targets), truth_(truth), standstill_mps_(standstill_mps), settle_s_(settle_s) {}

  bool observe(double t_s) override {
    const TargetsMessage* t = targets_.lastSent();
    const PlantReport* p = truth_.lastSent();
    if (!t || !t->emergency || !p) return false;
    cause_ = t->cause;
    const double v = std::hypot(p->truth.vx_mps, p->truth.vy_mps);
    if (!(v < standstill_mps_)) {
      standing_since_s_ = -1.0;
      return false;
    }
    if (standing_since_s_ < 0.0) standing_since_s_ = t_s;
    stopped_ = t_s - standing_since_s_ >= settle_s_;
    return stopped_;
  }
  bool stopped() const { return stopped_; }
  /// "" unless the run ended in a safe stop.
  std::string failure() const {
    return stopped_ ? std::string("safe stop after an emergency take-over (") + toString(cause_) + ")" : "";
  }

 private:
  const Link<TargetsMessage>& targets_;
  const Link<PlantReport>& truth_;
  double standstill_mps_, settle_s_;
  double standing_since_s_ = -1.0;
  bool stopped_ = false;
  TakeOver cause_ = TakeOver::kNone;
};

}  // namespace codrive::sim
