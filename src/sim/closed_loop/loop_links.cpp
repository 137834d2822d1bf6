#include "sim/closed_loop/loop_links.hpp"

#include <cmath>
#include <stdexcept>

namespace codrive::sim {
namespace {

/// Messages in flight on a link with this latency and sender period, with room to spare.
std::size_t capacity(double latency_s, double period_s) {
  return static_cast<std::size_t>(std::ceil(latency_s / period_s)) + 3;
}

}  // namespace

MpcDelayMode parseMpcDelayMode(const std::string& text) {
  if (text == "fixed") return MpcDelayMode::kFixed;
  if (text == "measured") return MpcDelayMode::kMeasured;
  throw std::invalid_argument("MPC delay mode must be fixed or measured, not '" + text + "'");
}

LoopLinks::LoopLinks(const LinkDelays& d, MpcDelayMode mpc_mode)
    : sensors(d.sensors_s, capacity(d.sensors_s, 1e-3)),
      estimate(0.0, 2),
      plan(0.0, 2),
      targets(mpc_mode == MpcDelayMode::kMeasured
                  ? Link<TargetsMessage>([](const TargetsMessage& m) { return m.computation_time_s; }, 64)
                  : Link<TargetsMessage>(d.mpc_computation_s, capacity(d.mpc_computation_s, 5e-3))),
      steering(d.steering_s, capacity(d.steering_s, 5e-3)),
      torque_request(0.0, 2),
      torque_bus(d.torque_bus_s, capacity(d.torque_bus_s, 1e-3)),
      truth(0.0, 2),
      llc_report(0.0, 2) {}

}  // namespace codrive::sim
