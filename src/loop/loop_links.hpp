#pragma once
// The links of the closed loop and their latencies, all from one place: the vehicle file's
// `sim: delays:` section (LinkDelays) and the MPC delay mode.
//
//   plant ─sensors─► estimator ─estimate─► MPC ─plan─► safety ─targets─► LLC ─steering─► plant
//                                 │                     (MPC computation)  │  (dead time)
//                                 └──► LLC, motor controller    LLC ─torque_request─► motor
//                                                   motor controller ─torque_bus─► plant
//   plant ─truth─► observers only (simulation ground truth); LLC ─llc_report─► observers;
//   motor controller ─motor_report─► observers.
#include <string>

#include "sim/car/car_params.hpp"
#include "loop/link.hpp"
#include "loop/messages.hpp"
#include "loop/mpc_delay_mode.hpp"

namespace codrive::sim {


struct LoopLinks {
  LoopLinks(const LinkDelays& delays, MpcDelayMode mpc_mode);

  Link<VehicleState> sensors;          ///< plant -> estimator: sensors_s
  Link<VehicleState> estimate;         ///< estimator -> MPC, safety, LLC, motor controller: 0
  Link<PlanMessage> plan;              ///< MPC -> safety (one process): 0
  Link<TargetsMessage> targets;        ///< safety -> LLC: the MPC's computation time
  Link<SteeringMessage> steering;      ///< LLC -> steering actuator: steering_s
  Link<TorqueMessage> torque_request;  ///< LLC -> motor controller (one unit): 0
  Link<TorqueMessage> torque_bus;      ///< motor controller -> inverters: torque_bus_s
  Link<PlantReport> truth;             ///< plant -> observers: 0
  Link<LlcReport> llc_report;          ///< LLC -> observers: 0
  Link<MotorReport> motor_report;      ///< motor controller -> observers: 0
};

}  // namespace codrive::sim
