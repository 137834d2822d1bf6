#include "loop/loop_links.hpp"

#include <cmath>
#include <stdexcept>

namespace codrive::sim {
namespace {

/// Messages in flight on a link with this latency, sized for a sender at up to 1 kHz with room
/// to spare (a faster sender would see the delay shrink).
std::size_t capacity(double latency_s) { return static_cast<std::size_t>(std::ceil(latency_s / 1e-3)) + 3; }

}  // namespace

LoopLinks::LoopLinks(const LinkDelays& d, MpcDelayMode mpc_mode)
    : sensors(d.sensors_s, capacity(d.sensors_s)),
      estimate(0.0, 2),
      plan(0.0, 2),
      targets(mpc_mode == MpcDelayMode::kMeasured
                  ? Link<TargetsMessage>([](const TargetsMessage& m) { return m.computation_time_s; }, 64)
                  : Link<TargetsMessage>(d.mpc_computation_s, capacity(d.mpc_computation_s))),
      steering(d.steering_s, capacity(d.steering_s)),
      torque_request(0.0, 2),
      torque_bus(d.torque_bus_s, capacity(d.torque_bus_s)),
      truth(0.0, 2),
      llc_report(0.0, 2),
      motor_report(0.0, 2) {}

}  // namespace codrive::sim
