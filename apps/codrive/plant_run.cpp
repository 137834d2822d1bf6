#include "plant_run.hpp"

#include <iostream>
#include <limits>

#include "dds/bindings.hpp"
#include "dds/dds_sender.hpp"
#include "dds/dds_subscription.hpp"
#include "dds/participant.hpp"
#include "deploy/plant_loop.hpp"
#include "report/output_file.hpp"
#include "report/summary_writer.hpp"

namespace codrive::app {

void addPlantServeOptions(CLI::App* sub, PlantServeOptions& o) {
  addRunOptions(sub, o.run);
  addCarProcessOptions(sub, o.process);
  sub->add_option("--command-timeout", o.command_timeout_s,
                  "no actuator command for this long [s] -> the car's failsafe (zero drive torque, full regen)")
      ->check(CLI::Range(0.005, 10.0))
      ->capture_default_str();
  sub->add_option("--estimate-delay", o.estimate_delay_s,
                  "a fault for tests: estimates leave this late [s] from --estimate-delay-from on")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--estimate-delay-from", o.estimate_delay_from_s, "when the estimate delay begins [s]")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--out", o.out, "output directory (summary.json, log.csv)")->required();
}

sim::RunSummary servePlant(const PlantServeOptions& o) {
  const RunConfig config = loadRunConfigFrom(o.run);
  const sim::RaceSetup referee = deploy::refereeRace(*config.track, config.vehicle);
  deploy::PlantSettings settings;
  settings.laps = o.run.laps;
  settings.noise = o.run.noise == "on";
  settings.seed = o.run.seed;
  settings.command_timeout_s = o.command_timeout_s;
  settings.estimate_delay_s = o.estimate_delay_s;
  settings.estimate_delay_from_s =
      o.estimate_delay_s > 0.0 ? o.estimate_delay_from_s : std::numeric_limits<double>::infinity();
  // the car waits for its computer: time for the computer's start (its TRO) beside the laps
  settings.max_time_s = o.process.max_time_s > 0.0 ? o.process.max_time_s : 120.0 + 60.0 * o.run.laps;
  settings.scoring = config.scoring;
  settings.threads = threadSettingsOf(o.process);

  const dds::Participant participant(ddsConfigOf(o.process));
  const rt::Epoch epoch = rt::Epoch::now();
  const dds::StampClock clock(epoch.realtime_ns);
  dds::DdsSender<VehicleState> state_out(participant, clock);
  deploy::PlantLoop loop(referee, carInputsOf(config).plant, settings, state_out);
  sim::Sender<sim::ActuatorsMessage>& actuators_in = loop.actuatorsIn();
  dds::DdsSubscription<sim::ActuatorsMessage> actuators(
      participant, clock, [&actuators_in](double, const sim::ActuatorsMessage& m) { actuators_in.send(m.t_s, m); });
  std::cerr << "codrive: plant serving on DDS domain " << participant.config().domain_id << " ("
            << state_out.topicName() << ", " << actuators.topicName() << ")\n";

  sim::RunSummary summary;
  {
    const StopOnSignal on_signal([&loop] { loop.stop(); });
    summary = loop.run(epoch.monotonic_ns);
  }
  summary.wall_clock->links.push_back(linkLatencyOf(actuators.topicName(), actuators.latency()));
  report::ensureDirectory(o.out);
  report::writeSummaryJson(summary, o.out + "/summary.json",
                           {{"process", "plant serve"},
                            {"laps", o.run.laps},
                            {"seed", o.run.seed},
                            {"command_timeout_s", o.command_timeout_s}});
  report::writeLogCsv(summary, o.out + "/log.csv");
  return summary;
}

}  // namespace codrive::app
