#pragma once
// How the MPC -> LLC link's latency is set (LoopOptions::mpc_delay, --mpc-delay).

namespace codrive::sim {

enum class MpcDelayMode {
  kFixed,     ///< the vehicle file's sim.delays.mpc_computation_s for every plan (reproducible)
  kMeasured,  ///< each plan's measured solve time (as fast as this machine solves)
};

inline const char* toString(MpcDelayMode m) { return m == MpcDelayMode::kMeasured ? "measured" : "fixed"; }

}  // namespace codrive::sim
