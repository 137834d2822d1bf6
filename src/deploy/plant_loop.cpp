#include "deploy/plant_loop.hpp"

#include <cmath>
#include <string>

#include "deploy/car_actuators.hpp"
#include "deploy/timing_report.hpp"
#include "loop/components/estimator_component.hpp"
#include "loop/components/plant_component.hpp"
#include "loop/loop_links.hpp"
#include "loop/observers/run_observers.hpp"
#include "loop/observers/scoring_observer.hpp"
#include "loop/world.hpp"
#include "realtime/shared_link.hpp"

namespace codrive::deploy {
namespace {

constexpr double kPlantPeriod_s = 1e-3;
constexpr int kLogEveryTicks = 5;  // a log row per 5 ms, as the simulated loop's
constexpr double kPlantStandstill_mps = 0.05;
constexpr double kPlantStandFor_s = 1.0;

std::size_t capacityFor(double latency_s) { return static_cast<std::size_t>(std::ceil(latency_s / 1e-3)) + 8; }

}  // namespace

namespace plant_parts {

/// New estimates of the estimator, on to the car's computer (and to the referee's log).
class EstimateOut final : public sim::Component {
 public:
  EstimateOut(sim::Receiver<VehicleState>& in, sim::Sender<VehicleState>& out, sim::Sender<VehicleState>& log)
      : in_(in), out_(out), log_(log) {}
  void step(double t_s) override {
    const VehicleState* est = in_.receive(t_s);
    if (!est || in_.deliveredCount() == seen_) return;
    seen_ = in_.deliveredCount();
    out_.send(t_s, *est);
    log_.send(t_s, *est);
  }

 private:
  sim::Receiver<VehicleState>& in_;
  sim::Sender<VehicleState>& out_;
  sim::Sender<VehicleState>& log_;
  std::uint64_t seen_ = 0;
};

/// A command as it reaches the car: the steering after the steering's dead time, the torques
/// (or speed) after the torque bus's, each from its own stamp.
class ActuatorsIn final : public sim::Sender<sim::ActuatorsMessage> {
 public:
  ActuatorsIn(rt::SharedLink<sim::SteeringMessage>& steering, rt::SharedLink<sim::ActuatorsMessage>& commands)
      : steering_(steering), commands_(commands) {}
  void send(double t_s, const sim::ActuatorsMessage& m) override {
    steering_.send(m.steering_t_s, sim::SteeringMessage{m.steering_t_s, m.steering_rad});
    commands_.send(t_s, m);
  }
  void prime(const sim::ActuatorsMessage& m) override { send(m.t_s, m); }

 private:
  rt::SharedLink<sim::SteeringMessage>& steering_;
  rt::SharedLink<sim::ActuatorsMessage>& commands_;
};

/// The referee's observers, and the end of the run: a failure of theirs (off the track, a
/// non-finite state, the time limit) at once; after the laps, or the car's failsafe, once the car
/// has stood for a second (the car's computer brings it to a stop after its laps).
class PlantEnd final : public sim::Observer {
 public:
  PlantEnd(std::vector<sim::Observer*> referee, const sim::RunObservers& run, const CarActuators& actuators,
           const sim::Link<sim::PlantReport>& truth)
      : referee_(std::move(referee)), run_(run), actuators_(actuators), truth_(truth) {}
  bool observe(double t_s) override {
    bool ends = false;
    for (sim::Observer* o : referee_) ends = o->observe(t_s) || ends;
    if (ends && !run_.laps().completed()) return true;
    if (!run_.laps().completed() && !actuators_.failsafe()) return false;
    const sim::PlantReport* r = truth_.lastSent();
    const bool stands = r && std::hypot(r->truth.vx_mps, r->truth.vy_mps) < kPlantStandstill_mps;
    if (!stands)
      standing_since_s_ = -1.0;
    else if (standing_since_s_ < 0.0)
      standing_since_s_ = t_s;
    return standing_since_s_ >= 0.0 && t_s - standing_since_s_ >= kPlantStandFor_s;
  }

 private:
  std::vector<sim::Observer*> referee_;
  const sim::RunObservers& run_;
  const CarActuators& actuators_;
  const sim::Link<sim::PlantReport>& truth_;
  double standing_since_s_ = -1.0;
};

}  // namespace plant_parts

sim::RaceSetup refereeRace(const track::TrackFile& world, const model::VehicleParams& body) {
  sim::RaceSetup r;
  r.stack.name = "car";
  r.world = sim::worldOf(world);
  r.track = r.world.track;
  r.track_name = r.track->name();
  r.vehicle = body;
  return r;
}

struct PlantLoop::Parts {
  Parts(const sim::CarParams& car, const PlantSettings& settings)
      : executor(settings.threads),
        links(car.delays, sim::MpcDelayMode::kFixed),
        steering(car.delays.steering_s, capacityFor(car.delays.steering_s)),
        commands(car.delays.torque_bus_s, capacityFor(car.delays.torque_bus_s)),
        estimate(
            [settings](const VehicleState& x) {
              return x.t_s >= settings.estimate_delay_from_s ? settings.estimate_delay_s : 0.0;
            },
            capacityFor(settings.estimate_delay_s)),
        torque(0.0, 2),
        actuators_in(steering, commands) {}

  rt::WallClockExecutor executor;
  sim::LoopLinks links;  // the plant thread's own, as the simulated loop's (the referee reads them)
  rt::SharedLink<sim::SteeringMessage> steering;
  rt::SharedLink<sim::ActuatorsMessage> commands;
  sim::Link<VehicleState> estimate;
  sim::Link<sim::TorqueMessage> torque;
  plant_parts::ActuatorsIn actuators_in;
  sim::RunSummary summary;
  std::unique_ptr<sim::EstimatorComponent> estimator;
  std::unique_ptr<plant_parts::EstimateOut> estimate_out;
  std::unique_ptr<CarActuators> car_actuators;
  std::unique_ptr<sim::PlantComponent> plant;
  std::unique_ptr<sim::RunObservers> run_observers;
  std::unique_ptr<sim::ScoringObserver> scoring;
  std::unique_ptr<plant_parts::PlantEnd> end;
  sim::CarParams car;
  PlantSettings settings;
};

PlantLoop::PlantLoop(const sim::RaceSetup& referee, const sim::CarParams& car_in, const PlantSettings& settings,
                     sim::Sender<VehicleState>& estimate_out)
    : parts_(std::make_unique<Parts>(car_in, settings)) {
  Parts& p = *parts_;
  p.car = car_in;
  p.settings = settings;
  p.car.sensors.noise_enabled = settings.noise;
  const track::ReferencePath& world = *referee.world.track;
  const Eigen::Vector2d p0 = world.position(0.0);
  p.estimator = std::make_unique<sim::EstimatorComponent>(
      p.car.sensors, settings.seed, p.car.delays.sensors_unstamped_s, p.links.sensors, p.estimate);
  p.estimate_out = std::make_unique<plant_parts::EstimateOut>(p.estimate, estimate_out, p.links.estimate);
  p.car_actuators = std::make_unique<CarActuators>(
      p.car, settings.command_timeout_s, CarActuators::Links{p.commands.addReader(), p.links.sensors, p.torque});
  p.plant = std::make_unique<sim::PlantComponent>(
      p.car, p0.x(), p0.y(), world.heading(0.0), kPlantPeriod_s,
      sim::PlantComponent::Links{p.steering.addReader(), p.torque, p.links.sensors, p.links.truth});
  sim::LoopOptions lo;
  lo.laps = settings.laps;
  lo.noise = settings.noise;
  lo.seed = settings.seed;
  lo.max_time_s = settings.max_time_s;
  lo.scoring = settings.scoring;
  p.run_observers = std::make_unique<sim::RunObservers>(referee, lo, p.links, sim::SlipBand{}, kPlantPeriod_s,
                                                        kLogEveryTicks, p.summary);
  p.scoring = std::make_unique<sim::ScoringObserver>(
      referee.world, track::BodyFootprint{referee.vehicle.corner_length_m, referee.vehicle.corner_width_m},
      p.car.chassis, p.run_observers->laps().monitor(), p.links.truth);
  std::vector<sim::Observer*> observers = p.run_observers->observers();
  observers.push_back(p.scoring.get());
  p.end = std::make_unique<plant_parts::PlantEnd>(observers, *p.run_observers, *p.car_actuators, p.links.truth);
  p.executor.add(*p.estimator, kPlantPeriod_s, "estimator", rt::Overrun::kCatchUp);
  p.executor.add(*p.estimate_out, kPlantPeriod_s, "estimate_out", rt::Overrun::kCatchUp);
  p.executor.add(*p.car_actuators, kPlantPeriod_s, "car_actuators", rt::Overrun::kCatchUp);
  p.executor.add(*p.plant, kPlantPeriod_s, "plant", rt::Overrun::kCatchUp);
  p.executor.observe(*p.end, kPlantPeriod_s);
}

PlantLoop::~PlantLoop() = default;

sim::Sender<sim::ActuatorsMessage>& PlantLoop::actuatorsIn() { return parts_->actuators_in; }
void PlantLoop::stop() { parts_->executor.stop(); }

sim::RunSummary PlantLoop::run(std::int64_t epoch_monotonic_ns) {
  Parts& p = *parts_;
  const double t_end = p.executor.run(1e9, epoch_monotonic_ns);
  sim::RunSummary& sum = p.summary;
  sum.plant = sim::PlantKind::kCar;
  sum.plant_params = p.car;
  sum.delays.steering_s = p.car.delays.steering_s;
  sum.delays.torque_bus_s = p.car.delays.torque_bus_s;
  sum.delays.sensors_s = p.car.delays.sensors_s;
  sum.delays.sensors_unstamped_s = p.car.delays.sensors_unstamped_s;
  sum.delays.mpc_computation_s = 0.0;  // the car's computer's own (its summary.json)
  sum.scoring = p.settings.scoring;
  p.scoring->writeTo(sum);
  p.run_observers->writeTo(sum, t_end);
  sim::RealtimeRun wall;
  wall.process = "plant serve";
  wall.fifo_priority = p.settings.threads.fifo_priority;
  wall.cpus = p.settings.threads.cpus;
  wall.components = realtimeComponents(p.executor.timings());
  wall.notes = p.executor.notes();
  if (p.car_actuators->failsafe()) {
    wall.events.push_back("t = " + std::to_string(p.car_actuators->failsafeSince_s()) +
                          " s: failsafe: no command for " + std::to_string(p.settings.command_timeout_s) +
                          " s, full regenerative braking");
    if (!sum.completed && sum.failure.empty()) sum.failure = "the car's failsafe stopped it (commands lost)";
  }
  sum.wall_clock = wall;
  return sum;
}

}  // namespace codrive::deploy
