#pragma once
// Options common to the closed-loop runners.
#include <cstdint>
#include <functional>
#include <string>

namespace codrive::sim {

struct LoopOptions {
  int laps = 5;                  ///< lap 1 from standstill, then flying laps
  std::string stack = "full";    ///< "full" or "baseline"
  bool noise = true;             ///< sensor noise (the car plant)
  std::uint64_t seed = 1;
  bool keep_log = true;
  double abort_excess_m = 3.0;   ///< stop when the body is this far off the track
  /// The MPC -> LLC link's latency (car plant): "fixed" (the vehicle file's
  /// sim.delays.mpc_computation_s, reproducible) or "measured" (each plan's solve time).
  std::string mpc_delay = "fixed";
  /// Called now and then with the fraction done (0..1), for progress display.
  std::function<void(double)> progress;
};

}  // namespace codrive::sim
