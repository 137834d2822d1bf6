#include "drive_run.hpp"

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "core/error.hpp"
#include "dds/bindings.hpp"
#include "dds/dds_sender.hpp"
#include "dds/dds_subscription.hpp"
#include "dds/participant.hpp"
#include "deploy/drive_loop.hpp"
#include "deploy/timing_report.hpp"
#include "report/output_file.hpp"
#include "report/summary_writer.hpp"

namespace codrive::app {
namespace {

deploy::DriveRoles rolesOf(const std::string& roles) {
  deploy::DriveRoles r{false, false};
  for (const std::string& role : CLI::detail::split(roles, ',')) {
    if (role == "planner")
      r.planner = true;
    else if (role == "controller")
      r.controller = true;
    else
      throw InputError("--run", 0, "unknown role '" + role + "' (planner, controller)");
  }
  return r;
}

/// The DDS ends of a drive process: what its roles send and receive.
struct DriveTransport {
  DriveTransport(const dds::Participant& p, const dds::StampClock& clock, deploy::DriveRoles roles) {
    if (roles.controller) actuators = std::make_unique<dds::DdsSender<sim::ActuatorsMessage>>(p, clock);
    if (roles.planner) mission_state = std::make_unique<dds::DdsSender<sim::MissionStateMessage>>(p, clock);
    if (roles.planner && !roles.controller) targets = std::make_unique<dds::DdsSender<sim::TargetsMessage>>(p, clock);
  }
  deploy::DriveOutputs outputs() { return {actuators.get(), targets.get(), mission_state.get()}; }

  std::unique_ptr<dds::DdsSender<sim::ActuatorsMessage>> actuators;
  std::unique_ptr<dds::DdsSender<sim::TargetsMessage>> targets;
  std::unique_ptr<dds::DdsSender<sim::MissionStateMessage>> mission_state;
};

nlohmann::json mpcJson(const deploy::DriveResult& r) {
  const sim::TimingStats t = sim::TimingStats::of(r.mpc_solve_s);
  return {{"solves", t.count},
          {"median_ms", t.median_ms},
          {"p99_ms", t.p99_ms},
          {"max_ms", t.max_ms},
          {"failures", r.mpc_failures}};
}

}  // namespace

void addDriveOptions(CLI::App* sub, DriveOptions& o) {
  addRunOptions(sub, o.run);
  addCarProcessOptions(sub, o.process);
  sub->add_option("--stack", o.stack, "a stack of --stacks-config (as simulate's)")->capture_default_str();
  sub->add_option("--run", o.roles,
                  "what this process runs: planner (MPC-Curv, mission, safety), controller (LLC, motor controller), "
                  "or both")
      ->capture_default_str();
  sub->add_option("--profile", o.profile, "the car's actuators: wheel_torques, axle_torques (ADS-DV) or ackermann")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, sim::ActuatorProfile>{{"wheel_torques", sim::ActuatorProfile::kWheelTorques},
                                                      {"axle_torques", sim::ActuatorProfile::kAxleTorques},
                                                      {"ackermann", sim::ActuatorProfile::kAckermann}}))
      ->default_str("wheel_torques");
  sub->add_option("--go", o.go, "auto (as soon as the car's estimate arrives) or topic (the mission topic's go)")
      ->check(CLI::IsMember({"auto", "topic"}))
      ->capture_default_str();
  sub->add_option("--wait", o.wait_s, "how long to wait for the estimate and the go [s]")
      ->check(CLI::Range(0.1, 1e6))
      ->capture_default_str();
  sub->add_option("--out", o.out, "output directory (summary.json)")->required();
}

nlohmann::json drive(const DriveOptions& o) {
  deploy::DriveSettings settings;
  settings.roles = rolesOf(o.roles);
  settings.laps = o.run.laps;
  settings.mpc_delay = o.run.mpc_delay;
  settings.profile = o.profile;
  settings.threads = threadSettingsOf(o.process);
  const RunConfig config = loadRunConfigFrom(o.run);
  const sim::RaceSetup race = prepareRaceFrom(config, o.run, o.stack);

  const dds::Participant participant(ddsConfigOf(o.process));
  const rt::Epoch epoch = rt::Epoch::now();
  const dds::StampClock clock(epoch.realtime_ns);
  DriveTransport transport(participant, clock, settings.roles);
  deploy::DriveLoop loop(race, config.llc, settings, transport.outputs());
  std::atomic<bool> go{o.go == "auto"};
  sim::Sender<VehicleState>& estimate_in = loop.estimateIn();
  sim::Sender<sim::MissionCommandMessage>& mission_in = loop.missionIn();
  sim::Sender<sim::TargetsMessage>& targets_in = loop.targetsIn();
  dds::DdsSubscription<VehicleState> state(participant, clock,
                                           [&](double sent_s, const VehicleState& x) { estimate_in.send(sent_s, x); });
  dds::DdsSubscription<sim::MissionCommandMessage> mission(participant, clock, [&](double sent_s, const auto& m) {
    if (m.command == sim::MissionCommand::kGo) go = true;
    mission_in.send(sent_s, m);
  });
  std::unique_ptr<dds::DdsSubscription<sim::TargetsMessage>> targets;
  if (settings.roles.controller && !settings.roles.planner)
    targets = std::make_unique<dds::DdsSubscription<sim::TargetsMessage>>(
        participant, clock, [&](double sent_s, const sim::TargetsMessage& m) { targets_in.send(sent_s, m); });
  if (transport.mission_state) transport.mission_state->prime({clock.now_s(), sim::MissionState::kReady, "", 0});

  std::cerr << "codrive: drive ready on DDS domain " << participant.config().domain_id << ", waiting for "
            << state.topicName() << (o.go == "topic" ? " and the go on " + mission.topicName() : "") << "\n";
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while ((state.receivedCount() == 0 || !go) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  nlohmann::json j = {{"process", "drive"},
                      {"stack", race.stack.name},
                      {"track", race.track_name},
                      {"roles", o.roles},
                      {"profile", sim::toString(o.profile)}};
  deploy::DriveResult result;
  if (state.receivedCount() > 0 && go) {
    std::cerr << "codrive: drive: go\n";
    const double max_s = o.process.max_time_s > 0.0 ? o.process.max_time_s : 120.0 + 60.0 * o.run.laps;
    const StopOnSignal on_signal([&loop] { loop.stop(); });
    result = loop.run(max_s, epoch.monotonic_ns);
  } else {
    result.mission_state = "ready";
    result.mission_cause = state.receivedCount() == 0 ? "no estimate arrived" : "no go arrived";
  }
  sim::RealtimeRun wall;
  wall.process = "drive";
  wall.fifo_priority = settings.threads.fifo_priority;
  wall.cpus = settings.threads.cpus;
  wall.components = deploy::realtimeComponents(result.components);
  wall.notes = result.notes;
  wall.links.push_back(linkLatencyOf(state.topicName(), state.latency()));
  if (targets) wall.links.push_back(linkLatencyOf(targets->topicName(), targets->latency()));
  if (result.take_over_t_s >= 0.0)
    wall.events.push_back("t = " + std::to_string(result.take_over_t_s) +
                          " s: safety layer took over: " + result.take_over);
  j["mission"] = {{"state", result.mission_state}, {"cause", result.mission_cause}, {"laps", result.laps}};
  j["take_over"] = {{"cause", result.take_over}, {"t_s", result.take_over_t_s}};
  j["mpc"] = mpcJson(result);
  j["duration_s"] = result.duration_s;
  j["wall_clock"] = report::wallClockJson(wall);
  report::ensureDirectory(o.out);
  report::openOutput(o.out + "/summary.json") << j.dump(2) << '\n';
  return j;
}

}  // namespace codrive::app
