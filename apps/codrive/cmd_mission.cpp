// codrive mission go|stop: the mission's go and emergency stop on the mission topic, as a team's
// mission node or remote emergency system sends them (docs/deployment.md).
#include <chrono>
#include <cstdio>
#include <thread>

#include "car_process.hpp"
#include "command.hpp"
#include "dds/bindings.hpp"
#include "dds/dds_sender.hpp"
#include "dds/participant.hpp"

namespace codrive::app {
namespace {

struct MissionOptions {
  sim::MissionCommand command = sim::MissionCommand::kGo;
  CarProcessOptions process;
  double wait_s = 10.0;
};

/// Waits for the car's computer to be there, sends the command, waits for its acknowledgement.
int sendMission(const MissionOptions& o) {
  const dds::Participant participant(ddsConfigOf(o.process));
  const dds::StampClock clock;
  dds::DdsSender<sim::MissionCommandMessage> mission(participant, clock);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (mission.matchedReaders() == 0 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (mission.matchedReaders() == 0) {
    std::fprintf(stderr, "codrive: error: no reader on %s within %.1f s (is codrive drive running on domain %d?)\n",
                 mission.topicName().c_str(), o.wait_s, participant.config().domain_id);
    return 3;
  }
  mission.send(clock.now_s(), {clock.now_s(), o.command});
  if (!mission.waitForAcks(o.wait_s)) {
    std::fprintf(stderr, "codrive: error: %s not acknowledged within %.1f s\n", sim::toString(o.command), o.wait_s);
    return 3;
  }
  std::printf("mission: %s sent on %s\n", sim::toString(o.command), mission.topicName().c_str());
  return 0;
}

}  // namespace

void addMissionCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("mission", "send the mission's go or emergency stop to codrive drive over DDS");
  auto o = std::make_shared<MissionOptions>();
  sub->add_option("command", o->command, "go or stop")
      ->required()
      ->transform(CLI::CheckedTransformer(std::map<std::string, sim::MissionCommand>{
          {"go", sim::MissionCommand::kGo}, {"stop", sim::MissionCommand::kStop}}));
  addDdsOptions(sub, o->process);
  sub->add_option("--wait", o->wait_s, "how long to wait for drive and its acknowledgement [s]")
      ->check(CLI::Range(0.1, 1e4))
      ->capture_default_str();
  sub->callback([&action, o] { action = [o] { return sendMission(*o); }; });
}

}  // namespace codrive::app
