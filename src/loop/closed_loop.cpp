#include "loop/closed_loop.hpp"

#include <cmath>
#include <memory>

#include "control/llc_config.hpp"
#include "loop/components/estimator_component.hpp"
#include "loop/components/fault_injector.hpp"
#include "loop/components/llc_component.hpp"
#include "loop/components/model_plant_component.hpp"
#include "loop/components/motor_component.hpp"
#include "loop/components/mpc_component.hpp"
#include "loop/components/plant_component.hpp"
#include "loop/components/safety_component.hpp"
#include "loop/executor.hpp"
#include "loop/loop_links.hpp"
#include "loop/stack_parts.hpp"
#include "loop/observers/run_observers.hpp"
#include "loop/observers/safe_stop_observer.hpp"
#include "loop/observers/scoring_observer.hpp"

namespace codrive::sim {

namespace {

constexpr double kPlantPeriod_s = 1e-3;  // plant, estimator and motor controller: 1 kHz
constexpr double kLlcPeriod_s = 5e-3;    // LLC: 200 Hz
const int kLogEveryTicks = static_cast<int>(std::lround(kLlcPeriod_s / kPlantPeriod_s));  // a row per LLC tick

/// The latencies the run had, as summary.json reports them.
void writeDelays(RunSummary& sum, const CarParams& car, MpcDelayMode mode) {
  sum.delays.steering_s = car.delays.steering_s;
  sum.delays.torque_bus_s = car.delays.torque_bus_s;
  sum.delays.sensors_s = car.delays.sensors_s;
  sum.delays.sensors_unstamped_s = car.delays.sensors_unstamped_s;
  sum.delays.mpc_mode = toString(mode);
  sum.delays.mpc_computation_s =
      mode == MpcDelayMode::kMeasured ? 1e-3 * sum.mpc.median_ms : car.delays.mpc_computation_s;
}

}  // namespace

RunSummary runOnCar(const RaceSetup& race, const CarInputs& car, const LoopOptions& opt) {
  const model::VehicleParams& p = race.vehicle;
  const StackSpec& stack = race.stack;
  const MpcDelayMode mpc_mode = opt.mpc_delay;

  CarParams car_params = car.plant;
  car_params.sensors.noise_enabled = opt.noise;
  const control::LlcConfig llc_config = withStackAids(car.llc, stack.aids);
  const control::LlcVehicle nominal = control::llcVehicleFrom(p);  // what the controllers know of the car
  const planning::MpcSettings mpc_settings = stackMpc(race);
  const double mpc_period_s = 1.0 / mpc_settings.rate_hz;
  const LatencyPrediction latency = stackLatency(race);

  // components and the links between them; the links hold every latency
  LoopLinks links(car_params.delays, mpc_mode);
  // the car stands on the world's start line, whatever the stack's map says
  const track::ReferencePath& world = *race.world.track;
  const Eigen::Vector2d p0 = world.position(0.0);
  PlantComponent plant(car_params, p0.x(), p0.y(), world.heading(0.0), kPlantPeriod_s,
                       {links.steering, links.torque_bus, links.sensors, links.truth}, opt.faults.plant);
  // injected faults sit between a producer and its link (tests of the safety layer)
  Link<VehicleState> estimate_raw(0.0, 2);
  Link<PlanMessage> plan_raw(0.0, 2);
  FaultInjector<VehicleState> estimate_fault(estimate_raw, links.estimate, opt.faults.estimate,
                                             opt.faults.estimate_lost);
  FaultInjector<PlanMessage> plan_fault(plan_raw, links.plan, opt.faults.plan, opt.faults.plan_lost);
  EstimatorComponent estimator(car_params.sensors, opt.seed, car_params.delays.sensors_unstamped_s, links.sensors,
                               opt.faults.onEstimate() ? estimate_raw : links.estimate);
  MpcComponent mpc(p, mpc_settings, race.line, race.track, links.estimate, opt.faults.onPlan() ? plan_raw : links.plan,
                   latency, stackGrip(race));
  SafetyComponent safety(p, race.emergency, race.track, {p.corner_length_m, p.corner_width_m},
                         {links.estimate, links.plan, links.targets});
  LlcComponent llc_component(stackLlc(stack, llc_config, nominal, mpc_period_s),
                             {links.targets, links.estimate, links.steering, links.torque_request, links.llc_report});
  MotorComponent motors(control::withVehicle(llc_config.motor, nominal), nominal.geometry(), kPlantPeriod_s,
                        links.torque_request, links.estimate, links.torque_bus, links.motor_report);

  Executor executor(kPlantPeriod_s);
  executor.add(estimator, kPlantPeriod_s);
  if (opt.faults.onEstimate()) executor.add(estimate_fault, kPlantPeriod_s);
  executor.add(mpc, mpc_period_s);
  if (opt.faults.onPlan()) executor.add(plan_fault, mpc_period_s);
  executor.add(safety, mpc_period_s);
  executor.add(llc_component, kLlcPeriod_s);
  executor.add(motors, kPlantPeriod_s);
  executor.add(plant, kPlantPeriod_s);

  // observers: laps and the end of the run, figures, log, progress; the referee; a safe stop
  RunSummary sum;
  RunObservers observers(race, opt, links, {llc_config.motor.slip_ratio_min_1, llc_config.motor.slip_ratio_max_1},
                         kPlantPeriod_s, kLogEveryTicks, sum);
  ScoringObserver scoring(race.world, {p.corner_length_m, p.corner_width_m}, car_params.chassis,
                          observers.laps().monitor(), links.truth);
  SafeStopObserver safe_stop(links.targets, links.truth);
  observers.attachTo(executor);
  executor.observe(scoring);
  executor.observe(safe_stop);

  const double t_end = executor.run(runTimeLimit_s(race, opt) + 1.0);

  sum.plant = PlantKind::kCar;
  sum.plant_params = car_params;
  if (safe_stop.stopped() && !observers.laps().completed()) sum.failure = safe_stop.failure();
  sum.scoring = opt.scoring;
  scoring.writeTo(sum);
  observers.writeTo(sum, t_end);
  writeDelays(sum, car_params, mpc_mode);
  return sum;
}

RunSummary runOnModel(const RaceSetup& race, const LoopOptions& opt) {
  const planning::MpcSettings mpc_settings = stackMpc(race);
  // no latency anywhere: the MPC's inputs act at once on its own model, which it sees exactly
  LinkDelays none;
  none.sensors_s = none.sensors_unstamped_s = none.steering_s = none.torque_bus_s = none.mpc_computation_s = 0.0;
  LoopLinks links(none, MpcDelayMode::kFixed);
  const track::ReferencePath& world = *race.world.track;
  const Eigen::Vector2d p0 = world.position(0.0);
  ModelPlantComponent plant(race.vehicle, mpc_settings.low_speed, p0.x(), p0.y(), world.heading(0.0),
                            kPlantPeriod_s, {links.plan, links.estimate, links.truth});
  // the model as it is: no grip correction, no latency prediction
  planning::GripCorrectionSettings grip = race.grip;
  grip.braking.enabled = grip.lateral.enabled = grip.tyre.enabled = false;
  MpcComponent mpc(race.vehicle, mpc_settings, race.line, race.track, links.estimate, links.plan, {}, grip);

  Executor executor(kPlantPeriod_s);
  executor.add(mpc, 1.0 / mpc_settings.rate_hz);
  executor.add(plant, kPlantPeriod_s);
  RunSummary sum;
  RunObservers observers(race, opt, links, {}, kPlantPeriod_s, kLogEveryTicks, sum);
  observers.attachTo(executor);

  const double t_end = executor.run(runTimeLimit_s(race, opt) + 1.0);

  sum.plant = PlantKind::kModel;
  sum.delays.mpc_mode = "none";
  observers.writeTo(sum, t_end);
  return sum;
}

}  // namespace codrive::sim
