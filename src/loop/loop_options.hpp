#pragma once
// Options common to the closed-loop runners.
#include <cstdint>
#include <functional>
#include <string>

#include "loop/messages.hpp"
#include "loop/mpc_delay_mode.hpp"
#include "loop/scoring.hpp"

namespace codrive::sim {

/// Faults injected into the loop, to test the safety layer (car plant); none by default. The
/// message faults are called with every new message on its link and may change it; a `lost`
/// one that answers true for a message's time drops it (the link's readers keep the newest
/// one before). The plant fault is called before every plant step with the car, which it may
/// change at run time (Car::setFrictionScale, holdSteering), and the commands as they reach the
/// actuators (a motor that gives no torque).
struct LoopFaults {
  std::function<void(double t_s, VehicleState&)> estimate;  ///< estimator -> MPC, safety, LLC, motors
  std::function<void(double t_s, PlanMessage&)> plan;       ///< MPC -> safety
  std::function<bool(double t_s)> estimate_lost;            ///< an estimator that stops sending
  std::function<bool(double t_s)> plan_lost;                ///< an MPC that sends no plan
  std::function<void(double t_s, Car&, ActuatorCommand&)> plant;

  bool onEstimate() const { return estimate || estimate_lost; }
  bool onPlan() const { return plan || plan_lost; }
};

struct LoopOptions {
  int laps = 5;                  ///< lap 1 from standstill, then flying laps
  bool noise = true;             ///< sensor noise (the car plant)
  std::uint64_t seed = 1;
  bool keep_log = true;
  double abort_excess_m = 3.0;   ///< stop when the body is this far off the track
  /// The MPC -> LLC link's latency (car plant).
  MpcDelayMode mpc_delay = MpcDelayMode::kFixed;
  double max_time_s = 0.0;       ///< simulated time at which the run ends (0: enough for the laps)
  ScoringSettings scoring;       ///< the penalties of a scored lap (config/scoring.yaml)
  LoopFaults faults;
  /// Called now and then with the fraction done (0..1), for progress display.
  std::function<void(double)> progress;
};

}  // namespace codrive::sim
