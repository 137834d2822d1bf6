#pragma once
// The messages between the closed loop's components, beyond the value types of core/signals.hpp
// (VehicleState for sensor samples and estimates). Every message carries the time it was
// produced (t_s) and nothing but values: no pointers, no references into a component, so each
// could cross a process boundary as it is.
#include <cmath>
#include <string>
#include <vector>

#include "control/low_level_controller.hpp"
#include "core/signals.hpp"
#include "model/state_layout.hpp"
#include "sim/car/car.hpp"
#include "solver/sqp/sqp_solver.hpp"

namespace codrive::sim {

/// MPC-Curv's result for one tick (MPC -> safety).
struct PlanMessage {
  double t_s = 0.0;                  ///< tick time (the plan's first stage)
  bool ok = false;                   ///< this tick's solve succeeded
  solver::SqpStatus outcome = solver::SqpStatus::NonFinite;  ///< how the solve ended
  int qp_iterations = 0;             ///< interior-point iterations of the tick's QPs
  int consecutive_failures = 0;
  double solve_time_s = 0.0;         ///< measured wall time of the solve
  double s_m = 0.0, n_m = 0.0, mu_rad = 0.0;  ///< the estimate in the centre-line frame
  /// the plan's predicted poses in the centre-line frame, one per stage (for the safety layer
  /// to judge against the real edges: it trusts its own track, not the planner's bounds)
  std::vector<double> plan_s_m, plan_n_m, plan_mu_rad;
  double vx_mps = 0.0;
  double grip_factor_1 = 1.0;        ///< the grip observer's braking correction in force
  double lateral_grip_factor_1 = 1.0;  ///< and its cornering correction
  TargetTrajectory targets;          ///< the LLC's targets from the plan
  /// the plan's first input (dF_M, ddelta, M_tv): what the planning model as the plant applies
  model::Input first_input = model::Input::Zero();
};

/// Why the safety layer took over.
enum class TakeOver {
  kNone = 0,
  kMpcFailures,        ///< the MPC failed emergency.failed_ticks_1 times in a row
  kPlanLeavesTrack,    ///< a plan from a pose inside the track runs the body past the edge
  kNonFiniteEstimate,  ///< the state estimate is not finite (NaN / inf)
  kNoPlan,             ///< no new plan for emergency.plan_max_age_s
  kStaleEstimate,      ///< the newest estimate's stamp is older than emergency.estimate_max_age_s
  kEstimateJump,       ///< the estimate jumped away from its own motion (a localisation jump)
  kDepartsFromPlan,    ///< the car is off its plan and its own motion leaves the track
  kEmergencyStop,      ///< the mission's emergency stop (the rules' remote stop)
  kMissionFinished,    ///< the mission's laps are done: the car stops on the track
};
inline const char* toString(TakeOver cause) {
  switch (cause) {
    case TakeOver::kNone: return "none";
    case TakeOver::kMpcFailures: return "mpc_failures";
    case TakeOver::kPlanLeavesTrack: return "plan_leaves_track";
    case TakeOver::kNonFiniteEstimate: return "non_finite_estimate";
    case TakeOver::kNoPlan: return "no_plan";
    case TakeOver::kStaleEstimate: return "stale_estimate";
    case TakeOver::kEstimateJump: return "estimate_jump";
    case TakeOver::kDepartsFromPlan: return "departs_from_plan";
    case TakeOver::kEmergencyStop: return "emergency_stop";
    case TakeOver::kMissionFinished: return "mission_finished";
  }
  return "?";
}

/// The estimate's pose, velocities and steering are all finite (what a planner can start from).
inline bool finiteEstimate(const VehicleState& x) {
  for (double v : {x.x_m, x.y_m, x.psi_rad, x.vx_mps, x.vy_mps, x.r_radps, x.delta_rad})
    if (!std::isfinite(v)) return false;
  return true;
}

/// What the LLC is to follow (safety -> LLC): the MPC's targets or the emergency stop.
struct TargetsMessage {
  double t_s = 0.0;                  ///< the MPC tick it answers
  bool emergency = false;            ///< the safety layer has taken over
  TakeOver cause = TakeOver::kNone;  ///< why (kNone while the MPC drives)
  double computation_time_s = 0.0;   ///< the MPC's solve time (the measured link delay)
  TargetTrajectory targets;
};

struct SteeringMessage {
  double t_s = 0.0;
  double steering_rad = 0.0;         ///< requested road-wheel angle
};

struct TorqueMessage {
  double t_s = 0.0;
  WheelArray torque_nm{};
};

/// What the LLC did this tick, for the observers (LLC -> log, metrics).
struct LlcReport {
  double t_s = 0.0;
  double estimate_vx_mps = 0.0;      ///< the speed the LLC saw
  double compute_time_s = 0.0;       ///< wall time of the tick
  ActuatorCommand command;           ///< torque requests and steering command
  control::LlcDiagnostics diagnostics;
};

/// What the motor controller did this tick, for the observers (motor controller -> log).
struct MotorReport {
  double t_s = 0.0;
  /// its slip ratios: the measured wheel speeds against the ground speeds of the estimate,
  /// (omega R - v) / max(|v|, v_min) as the plant's
  WheelArray slip_ratio_1{};
};

/// The plant's truth (simulation only: for the observers, never for a controller).
struct PlantReport {
  double t_s = 0.0;
  VehicleState truth;                ///< incl. the IMU accelerations and the shaft angle
  CarOutputs outputs;
  ActuatorCommand applied;           ///< the commands as they reached the actuators
  WheelArray motor_torque_nm{};      ///< the torques the motors apply at the wheels
  WheelArray brake_torque_nm{};      ///< the friction brakes' torque magnitudes (against the rotation)
};

}  // namespace codrive::sim
