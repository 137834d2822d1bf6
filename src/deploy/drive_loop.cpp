#include "deploy/drive_loop.hpp"

#include <stdexcept>

#include "control/llc_vehicle.hpp"
#include "deploy/actuator_output.hpp"
#include "deploy/mission_component.hpp"
#include "loop/components/llc_component.hpp"
#include "loop/components/motor_component.hpp"
#include "loop/components/mpc_component.hpp"
#include "loop/components/safety_component.hpp"
#include "loop/stack_parts.hpp"
#include "realtime/shared_link.hpp"

namespace codrive::deploy {
namespace {

constexpr double kMotorPeriod_s = 1e-3;
constexpr double kLlcPeriod_s = 5e-3;

/// The MPC -> LLC link: the stack's budget (fixed) or as long as the solve took (measured).
std::unique_ptr<rt::SharedLink<sim::TargetsMessage>> targetsLink(sim::MpcDelayMode mode, double budget_s) {
  if (mode == sim::MpcDelayMode::kMeasured)
    return std::make_unique<rt::SharedLink<sim::TargetsMessage>>(
        [](const sim::TargetsMessage& m) { return m.computation_time_s; }, 64);
  return std::make_unique<rt::SharedLink<sim::TargetsMessage>>(budget_s, 64);
}

}  // namespace

namespace drive_parts {

/// Ends the run once no estimate has come for a while after the first (the car is gone).
class EstimateLost final : public sim::Observer {
 public:
  EstimateLost(sim::Receiver<VehicleState>& estimate, double after_s) : estimate_(estimate), after_s_(after_s) {}
  bool observe(double t_s) override {
    const VehicleState* est = estimate_.receive(t_s);
    return est && t_s - est->t_s > after_s_;
  }

 private:
  sim::Receiver<VehicleState>& estimate_;
  double after_s_;
};

/// The planner's record: each plan's solve, the first take-over, the mission's end.
class PlannerRecord final : public sim::Observer {
 public:
  PlannerRecord(sim::Receiver<sim::PlanMessage>& plan, const sim::SafetyComponent& safety,
                const MissionComponent& mission, DriveResult& result)
      : plan_(plan), safety_(safety), mission_(mission), result_(result) {}
  bool observe(double t_s) override {
    const sim::PlanMessage* plan = plan_.receive(t_s);
    if (plan && plan_.deliveredCount() != seen_) {
      seen_ = plan_.deliveredCount();
      result_.mpc_solve_s.push_back(plan->solve_time_s);
      if (!plan->ok) ++result_.mpc_failures;
    }
    if (safety_.cause() != sim::TakeOver::kNone && result_.take_over_t_s < 0.0) {
      result_.take_over = sim::toString(safety_.cause());
      result_.take_over_t_s = t_s;
    }
    result_.mission_state = sim::toString(mission_.state());
    result_.mission_cause = mission_.cause();
    result_.laps = mission_.laps();
    return mission_.done();
  }

 private:
  sim::Receiver<sim::PlanMessage>& plan_;
  const sim::SafetyComponent& safety_;
  const MissionComponent& mission_;
  DriveResult& result_;
  std::uint64_t seen_ = 0;
};

/// A link nobody in this process reads (the LLC's and motor controller's reports).
template <class T>
struct Discard final : sim::Sender<T> {
  void send(double, const T&) override {}
  void prime(const T&) override {}
};

}  // namespace drive_parts

struct DriveLoop::Parts {
  DriveResult result;
  rt::WallClockExecutor executor;
  rt::SharedLink<VehicleState> estimate{0.0, 4};
  rt::SharedLink<sim::PlanMessage> plan{0.0, 4};
  rt::SharedLink<sim::MissionCommandMessage> mission{0.0, 16};
  std::unique_ptr<rt::SharedLink<sim::TargetsMessage>> targets;
  rt::SharedLink<sim::SteeringMessage> steering{0.0, 4};
  rt::SharedLink<sim::TorqueMessage> torque_request{0.0, 4}, torque_bus{0.0, 4};
  drive_parts::Discard<sim::LlcReport> llc_report;
  drive_parts::Discard<sim::MotorReport> motor_report;
  drive_parts::Discard<sim::MissionStateMessage> no_mission_state;
  std::unique_ptr<sim::MpcComponent> mpc;
  std::unique_ptr<sim::SafetyComponent> safety;
  std::unique_ptr<MissionComponent> mission_component;
  std::unique_ptr<drive_parts::PlannerRecord> record;
  std::unique_ptr<sim::LlcComponent> llc;
  std::unique_ptr<sim::MotorComponent> motors;
  std::unique_ptr<ActuatorOutput> actuators;
  std::unique_ptr<drive_parts::EstimateLost> lost;

  explicit Parts(const rt::ThreadSettings& threads) : executor(threads) {}
};

DriveLoop::DriveLoop(const sim::RaceSetup& race, const control::LlcConfig& llc_file, const DriveSettings& settings,
                     DriveOutputs out)
    : parts_(std::make_unique<Parts>(settings.threads)) {
  Parts& p = *parts_;
  const DriveRoles roles = settings.roles;
  if (!roles.planner && !roles.controller) throw std::invalid_argument("DriveLoop: neither planner nor controller");
  if (roles.controller && !out.actuators)
    throw std::invalid_argument("DriveLoop: a controller needs an actuator output");
  if (roles.planner && !roles.controller && !out.targets)
    throw std::invalid_argument("DriveLoop: a planner alone needs a targets output");
  const model::VehicleParams& vehicle = race.vehicle;
  // a car whose motors cannot vector torque (axle torques, or its own speed control): MPC-Curv
  // plans without M_tv and the LLC's split falls back to the load-proportional one (no yaw moment)
  const bool torque_vectoring = settings.profile == sim::ActuatorProfile::kWheelTorques;
  planning::MpcSettings mpc_settings = sim::stackMpc(race);
  mpc_settings.torque_vectoring = mpc_settings.torque_vectoring && torque_vectoring;
  const double mpc_period_s = 1.0 / mpc_settings.rate_hz;
  p.targets = targetsLink(settings.mpc_delay, mpc_settings.computation_delay_s);

  if (roles.planner) {
    sim::Sender<sim::TargetsMessage>& targets_out = roles.controller ? *p.targets : *out.targets;
    p.mpc = std::make_unique<sim::MpcComponent>(vehicle, mpc_settings, race.line, race.track, p.estimate.addReader(),
                                                p.plan, sim::stackLatency(race), sim::stackGrip(race));
    p.safety = std::make_unique<sim::SafetyComponent>(
        vehicle, race.emergency, race.track, sim::BodyGeometry{vehicle.corner_length_m, vehicle.corner_width_m},
        sim::SafetyComponent::Links{p.estimate.addReader(), p.plan.addReader(), targets_out});
    p.mission_component = std::make_unique<MissionComponent>(
        settings.laps, race.track->length(), *p.safety,
        MissionComponent::Links{p.mission.addReader(), p.plan.addReader(), p.estimate.addReader(),
                                out.mission_state ? *out.mission_state : p.no_mission_state});
    p.record =
        std::make_unique<drive_parts::PlannerRecord>(p.plan.addReader(), *p.safety, *p.mission_component, p.result);
    p.executor.add(*p.mpc, mpc_period_s, "mpc");
    p.executor.add(*p.mission_component, mpc_period_s, "mission");
    p.executor.add(*p.safety, mpc_period_s, "safety");
    p.executor.observe(*p.record, mpc_period_s);
  }
  if (roles.controller) {
    control::LlcConfig llc_config = sim::withStackAids(llc_file, race.stack.aids);
    if (!torque_vectoring) llc_config.full.yaw.kp_nm_per_radps = llc_config.baseline.yaw.kp_nm_per_radps = 0.0;
    const control::LlcVehicle nominal = control::llcVehicleFrom(vehicle);
    p.llc = std::make_unique<sim::LlcComponent>(sim::stackLlc(race.stack, llc_config, nominal, mpc_period_s),
                                                sim::LlcComponent::Links{p.targets->addReader(), p.estimate.addReader(),
                                                                         p.steering, p.torque_request, p.llc_report});
    p.motors = std::make_unique<sim::MotorComponent>(control::withVehicle(llc_config.motor, nominal),
                                                     nominal.geometry(), kMotorPeriod_s, p.torque_request.addReader(),
                                                     p.estimate.addReader(), p.torque_bus, p.motor_report);
    p.actuators =
        std::make_unique<ActuatorOutput>(settings.profile, llc_config.full.sampler.delay_shift_s,
                                         ActuatorOutput::Links{p.steering.addReader(), p.torque_bus.addReader(),
                                                               p.targets->addReader(), *out.actuators});
    p.executor.add(*p.llc, kLlcPeriod_s, "llc");
    p.executor.add(*p.motors, kMotorPeriod_s, "motor_controller");
    p.executor.add(*p.actuators, kMotorPeriod_s, "actuator_output");
  }
  p.lost = std::make_unique<drive_parts::EstimateLost>(p.estimate.addReader(), settings.estimate_lost_s);
  p.executor.observe(*p.lost, roles.controller ? kLlcPeriod_s : mpc_period_s);
}

DriveLoop::~DriveLoop() = default;

sim::Sender<VehicleState>& DriveLoop::estimateIn() { return parts_->estimate; }
sim::Sender<sim::TargetsMessage>& DriveLoop::targetsIn() { return *parts_->targets; }
sim::Sender<sim::MissionCommandMessage>& DriveLoop::missionIn() { return parts_->mission; }
void DriveLoop::stop() { parts_->executor.stop(); }

DriveResult DriveLoop::run(double max_duration_s, std::int64_t epoch_monotonic_ns) {
  Parts& p = *parts_;
  p.result.duration_s = p.executor.run(max_duration_s, epoch_monotonic_ns);
  p.result.components = p.executor.timings();
  p.result.notes = p.executor.notes();
  return p.result;
}

}  // namespace codrive::deploy
