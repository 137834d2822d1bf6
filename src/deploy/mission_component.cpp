#include "deploy/mission_component.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::deploy {
namespace {

constexpr double kStandstill_mps = 0.1;
constexpr double kStandstillFor_s = 1.0;
constexpr double kPublishEvery_s = 1.0;
constexpr double kCarGoneAfter_s = 2.0;  // no estimate this long after a stop: nothing left to stop

}  // namespace

MissionComponent::MissionComponent(int laps, double track_length_m, sim::SafetyComponent& safety, Links links)
    : laps_wanted_(laps), track_length_m_(track_length_m), safety_(safety), links_(links) {
  message_.state = sim::MissionState::kDriving;  // the executor runs from the go on
}

void MissionComponent::step(double t_s) {
  const sim::MissionState before = message_.state;
  const sim::MissionCommandMessage* command = links_.commands.receive(t_s);
  if (command && links_.commands.deliveredCount() != commands_seen_) {
    commands_seen_ = links_.commands.deliveredCount();
    if (command->command == sim::MissionCommand::kStop) safety_.requestStop(sim::TakeOver::kEmergencyStop);
  }
  // a lap: the plan's start wraps past the start line (a jump back of more than half the track)
  // after more than half a lap of progress (a car that starts on the line may first be seen just
  // behind it)
  const sim::PlanMessage* plan = links_.plan.receive(t_s);
  if (plan && links_.plan.deliveredCount() != plans_seen_) {
    plans_seen_ = links_.plan.deliveredCount();
    if (have_s_) {
      const double half = 0.5 * track_length_m_;
      double ds = plan->s_m - last_s_m_;
      if (ds < -half) ds += track_length_m_;
      if (ds > half) ds -= track_length_m_;
      travelled_m_ += ds;
      if (last_s_m_ - plan->s_m > half) {
        if (travelled_m_ > half) ++message_.laps;
        travelled_m_ = 0.0;
      }
    }
    last_s_m_ = plan->s_m;
    have_s_ = true;
  }
  const VehicleState* est = links_.estimate.receive(t_s);
  if (laps_wanted_ > 0 && static_cast<int>(message_.laps) >= laps_wanted_) finish();

  const sim::TakeOver cause = safety_.cause();
  if (cause != sim::TakeOver::kNone) {
    message_.state =
        cause == sim::TakeOver::kMissionFinished ? sim::MissionState::kFinished : sim::MissionState::kEmergency;
    message_.cause = sim::toString(cause);
    const bool stands = est && std::abs(est->vx_mps) < kStandstill_mps;
    if (!stands)
      stood_since_s_ = -1.0;
    else if (stood_since_s_ < 0.0)
      stood_since_s_ = t_s;
    const bool gone = !est || t_s - est->t_s > kCarGoneAfter_s;
    done_ = gone || (stood_since_s_ >= 0.0 && t_s - stood_since_s_ >= kStandstillFor_s);
  }
  if (message_.state != before || t_s - last_publish_s_ >= kPublishEvery_s) publish(t_s);
}

void MissionComponent::finish() {
  if (message_.state == sim::MissionState::kDriving) {
    message_.state = sim::MissionState::kFinished;
    message_.cause = "laps_done";
  }
  if (safety_.stopFitsAhead()) safety_.requestStop(sim::TakeOver::kMissionFinished);
}

void MissionComponent::publish(double t_s) {
  message_.t_s = t_s;
  links_.state.send(t_s, message_);
  last_publish_s_ = t_s;
}

}  // namespace codrive::deploy
