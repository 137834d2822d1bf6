#pragma once
// The car (codrive plant serve): the four-wheel car and its estimator on the wall clock at 1 kHz,
// one thread, as a team's simulator would run beside their stack. Commands arrive from any thread
// on actuatorsIn() and reach the actuators after the car's own dead times (sim: delays:
// steering_s, torque_bus_s); the estimate leaves on the given sender. The car's failsafe brakes it
// when the commands stop (CarActuators). The run is refereed as the simulated loop's (laps on the
// world, the body's excess, cones) and ends after the laps, or a failsafe, once the car stands.
#include <limits>
#include <memory>

#include "loop/car_messages.hpp"
#include "loop/link_ends.hpp"
#include "loop/race_setup.hpp"
#include "loop/run_summary.hpp"
#include "loop/scoring.hpp"
#include "realtime/wall_clock_executor.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::deploy {

struct PlantSettings {
  int laps = 5;
  bool noise = true;
  std::uint64_t seed = 1;
  double command_timeout_s = 0.1;  ///< no new command this long -> the car's failsafe
  /// A fault for the tests of the car's computer: from estimate_delay_from_s on, every estimate
  /// leaves estimate_delay_s late.
  double estimate_delay_s = 0.0;
  double estimate_delay_from_s = std::numeric_limits<double>::infinity();
  double max_time_s = 0.0;  ///< 0: enough for the laps
  sim::ScoringSettings scoring;
  rt::ThreadSettings threads;
};

/// The race as the referee needs it: the world, its track, the car's body (no TRO, no stack).
sim::RaceSetup refereeRace(const track::TrackFile& world, const model::VehicleParams& body);

class PlantLoop {
 public:
  PlantLoop(const sim::RaceSetup& referee, const sim::CarParams& car, const PlantSettings& settings,
            sim::Sender<VehicleState>& estimate_out);
  ~PlantLoop();
  sim::Sender<sim::ActuatorsMessage>& actuatorsIn();
  /// Runs until the end (or stop()); the summary as simulate's, with its wall_clock part but the
  /// links' latencies (the transport's) left to the caller.
  sim::RunSummary run(std::int64_t epoch_monotonic_ns = 0);
  void stop();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace codrive::deploy
