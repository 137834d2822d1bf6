// Cost of one LLC tick (budget 5 ms at 200 Hz), of the torque split with and without active
// wheel limits, and of one motor-controller step (1 kHz).
#include <benchmark/benchmark.h>

#include "control/baseline_llc.hpp"
#include "control/llc.hpp"
#include "control/llc_config.hpp"
#include "control/motor_controller.hpp"
#include "control/normal_load_estimator.hpp"
#include "control/torque_allocator.hpp"

namespace {

using namespace codrive;
using namespace codrive::control;

TargetTrajectory horizon() {
  TargetTrajectory tr;
  for (int k = 0; k <= 40; ++k) {
    tr.t_s.push_back(0.0375 * k);
    tr.ax_mps2.push_back(2.0);
    tr.vx_mps.push_back(10.0 + 0.075 * k);
    tr.r_radps.push_back(0.4);
    tr.delta_rad.push_back(0.1);
    tr.ddelta_radps.push_back(0.0);
    tr.fm_n.push_back(500.0);
    tr.mtv_nm.push_back(100.0);
  }
  return tr;
}

VehicleState state() {
  VehicleState s;
  s.vx_mps = 12.0;
  s.r_radps = 0.35;
  s.ax_mps2 = 1.8;
  s.ay_mps2 = 4.2;
  s.delta_rad = 0.09;
  s.omega_radps = {52.0, 52.0, 52.0, 52.0};
  return s;
}

/// The bundled tuning and car (config/llc.yaml, config/vehicle.yaml), as the closed loop runs them.
const LlcConfig& config() {
  static const LlcConfig c = loadLlcConfig(std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml");
  return c;
}
LlcVehicle car() {
  return llcVehicleFrom(codrive::model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml"));
}
const LlcGains& gains(const LlcGains*) { return config().full; }
const BaselineLlcGains& gains(const BaselineLlcGains*) { return config().baseline; }

Llc make(const LlcGains& g) { return Llc(g, car()); }
BaselineLlc make(const BaselineLlcGains& g) { return BaselineLlc(g, car(), 1.0 / 40.0); }  // held one MPC period

template <class Controller, class Gains>
void stepController(benchmark::State& bench) {
  Controller llc = make(gains(static_cast<const Gains*>(nullptr)));
  llc.setTrajectory(horizon());
  const VehicleState s = state();
  double t = 0.0;
  for (auto _ : bench) {
    ActuatorCommand c = llc.step(t, s);
    benchmark::DoNotOptimize(c);
    t += 0.005;
    if (t > 1.4) t = 0.0;
  }
}
BENCHMARK_TEMPLATE(stepController, Llc, LlcGains);
BENCHMARK_TEMPLATE(stepController, BaselineLlc, BaselineLlcGains);

void allocate(benchmark::State& bench, double total_nm, double moment_nm) {
  const LlcVehicle vehicle = car();
  const TorqueAllocator allocator(vehicle.geometry(), vehicle.wheel_radius_m);
  const WheelArray fz = normalLoads_n(vehicle, 15.0, 3.0, 12.0, 0.02);
  const WheelArray lo{-375.0, -375.0, -375.0, -375.0};
  const WheelArray hi{375.0, 375.0, 375.0, 375.0};
  for (auto _ : bench) {
    TorqueAllocation a = allocator.allocate(total_nm, moment_nm, fz, 0.2, lo, hi);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK_CAPTURE(allocate, within_limits, 600.0, 300.0);
BENCHMARK_CAPTURE(allocate, limited, 1500.0, 400.0);

void motorStep(benchmark::State& bench) {
  MotorController mc(withVehicle(config().motor, car()));
  const WheelArray request{300.0, 300.0, 300.0, 300.0};
  const WheelArray omega{60.0, 50.0, 52.0, 70.0};
  const WheelArray v{12.0, 12.0, 12.0, 12.0};
  for (auto _ : bench) {
    WheelArray t = mc.step(request, omega, v, 1e-3);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(motorStep);

}  // namespace

BENCHMARK_MAIN();
