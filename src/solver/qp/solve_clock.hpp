#pragma once
// The clock a solver's deadline runs on.
namespace codrive::solver {

/// ThreadCpu (the default) counts the time the solving thread runs: on a machine shared with
/// other work (the simulator's other components, tests and builds in parallel) a solve that is
/// preempted is not cut short for time it never got, so outcomes depend on the work done, not on
/// the load. On the car, where the MPC owns its core, thread time and wall time agree. Steady is
/// wall time, for a caller that must bound latency however busy the machine is.
enum class SolveClock { ThreadCpu, Steady };

/// Seconds on `clock` from an arbitrary origin (differences only).
double clockSeconds(SolveClock clock);

}  // namespace codrive::solver
