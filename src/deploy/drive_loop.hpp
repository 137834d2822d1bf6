#pragma once
// The car's computer (codrive drive): the stack's components on the wall clock, as in the
// simulated loop (closed_loop.cpp) but each rate on its own thread: MPC-Curv, the mission and the
// safety layer at 40 Hz (the planner), the LLC at 200 Hz, the motor controller and the actuator
// output at 1 kHz (the controller). A process runs the planner, the controller or both (the split
// is configuration); the links that leave it are the transport's (DDS in codrive drive), the ones
// inside are SharedLinks. What arrives from outside is sent on the loop's *In() ends, from any
// thread, stamped on this process's clock.
#include <memory>
#include <string>
#include <vector>

#include "control/llc_config.hpp"
#include "loop/car_messages.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"
#include "loop/mpc_delay_mode.hpp"
#include "loop/race_setup.hpp"
#include "realtime/wall_clock_executor.hpp"

namespace codrive::deploy {

struct DriveRoles {
  bool planner = true;     ///< MPC-Curv, mission, safety layer
  bool controller = true;  ///< LLC, motor controller, actuator output
};

struct DriveSettings {
  DriveRoles roles;
  int laps = 0;  ///< the mission's laps (0: until stopped)
  /// MPC -> LLC: the stack's computation_delay_s (fixed) or the solve as it happens (measured)
  sim::MpcDelayMode mpc_delay = sim::MpcDelayMode::kFixed;
  sim::ActuatorProfile profile = sim::ActuatorProfile::kWheelTorques;
  rt::ThreadSettings threads;
  /// The run ends when no estimate has come for this long (the car is gone) [s].
  double estimate_lost_s = 2.0;
};

/// The ends that leave the process (null where this process's roles send nothing there).
struct DriveOutputs {
  sim::Sender<sim::ActuatorsMessage>* actuators = nullptr;         ///< controller -> car
  sim::Sender<sim::TargetsMessage>* targets = nullptr;             ///< planner -> a controller elsewhere
  sim::Sender<sim::MissionStateMessage>* mission_state = nullptr;  ///< planner -> everyone
};

/// What a drive run did, for its summary.json.
struct DriveResult {
  std::string mission_state = "driving", mission_cause;
  int laps = 0;
  std::string take_over = "none";  ///< the safety layer's cause (TakeOver), as it took over first
  double take_over_t_s = -1.0;
  std::vector<double> mpc_solve_s;  ///< each plan's solve time
  int mpc_failures = 0;
  std::vector<rt::ComponentTiming> components;
  std::vector<std::string> notes;
  double duration_s = 0.0;
};

class DriveLoop {
 public:
  DriveLoop(const sim::RaceSetup& race, const control::LlcConfig& llc, const DriveSettings& settings,
            DriveOutputs outputs);
  ~DriveLoop();
  sim::Sender<VehicleState>& estimateIn();
  sim::Sender<sim::TargetsMessage>& targetsIn();  ///< a controller without the planner
  sim::Sender<sim::MissionCommandMessage>& missionIn();

  /// Runs for at most max_duration_s, on the clock of epoch_monotonic_ns (0: the start).
  DriveResult run(double max_duration_s, std::int64_t epoch_monotonic_ns = 0);
  void stop();  ///< from any thread or a signal handler

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace codrive::deploy
