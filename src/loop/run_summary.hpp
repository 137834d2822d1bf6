#pragma once
// What a closed-loop run reports (summary.json of the design contract) and logs (log.csv).
#include "loop/plant_kind.hpp"
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/signals.hpp"
#include "sim/car/car_params.hpp"
#include "loop/lap_monitor.hpp"
#include "solver/sqp/sqp_solver.hpp"
#include "loop/scoring.hpp"
#include "track/body_clearance.hpp"
#include "track/cone_map_repair.hpp"

namespace codrive::sim {

struct TimingStats {
  int count = 0;
  double median_ms = 0.0, p99_ms = 0.0, max_ms = 0.0, mean_ms = 0.0;
  static TimingStats of(std::vector<double> samples_s);
};

/// The plant's truth at a log row: simulation only, what no car's computer has (log.csv's
/// columns prefixed true_).
struct LogTruth {
  double x_m, y_m, psi_rad, vx_mps, vy_mps, r_radps, ax_mps2, ay_mps2, delta_rad;
  double s_m, n_m, mu_rad, excess_m;  ///< the lap monitor's, on the real track
  WheelArray torque_nm;               ///< applied at the wheels (the motors' less the friction brakes')
  WheelArray slip_ratio_1;            ///< the plant's kinematic slip ratios
  /// The pose, velocities, IMU and steering angle of the plant's state.
  void setState(const VehicleState& s) {
    x_m = s.x_m;
    y_m = s.y_m;
    psi_rad = s.psi_rad;
    vx_mps = s.vx_mps;
    vy_mps = s.vy_mps;
    r_radps = s.r_radps;
    ax_mps2 = s.ax_mps2;
    ay_mps2 = s.ay_mps2;
    delta_rad = s.delta_rad;
  }
};

/// One row per LLC tick (200 Hz) of log.csv: what the car's computer has (the estimate, its
/// track position, the commands it sent, the controllers' internals), then the truth.
struct LogRow {
  double t_s;      ///< the computer's clock at the row
  double t_est_s;  ///< the estimate's stamp
  /// the estimate; delta_rad the measured steering angle
  double x_m, y_m, psi_rad, vx_mps, vy_mps, r_radps, ax_mps2, ay_mps2, delta_rad;
  double s_m, n_m, mu_rad;  ///< the estimate projected onto the track (the car's own track position)
  double target_ax_mps2, target_r_radps, target_delta_rad, delta_cmd_rad;
  /// the torques the motor controller sent to the inverters (before the torque bus)
  double torque_fl_nm, torque_fr_nm, torque_rl_nm, torque_rr_nm;
  double yaw_moment_nm, mtv_plan_nm, fm_plan_n;
  /// the slip ratios as the car estimates them: measured wheel speeds against the estimated
  /// ground speeds (the traction control's)
  double slip_fl_1, slip_fr_1, slip_rl_1, slip_rr_1;
  double delay_shift_s;  ///< the LLC's target lead (full: adapted to the measured delays)
  double grip_factor_1;  ///< the MPC's braking grip correction (full: grip observer)
  double lateral_grip_factor_1;  ///< its cornering grip correction
  int lap;
  bool emergency;
  LogTruth truth;
};

/// One MPC-Curv step: its tick, the solve's measured wall time, whether it succeeded
/// (mpc_steps.csv).
struct MpcStepRecord {
  double t_s = 0.0, solve_s = 0.0;
  bool ok = false;
};

/// A cone the body touched: when, where the car was, which cone (summary.json `contacts`).
struct ConeContact {
  int lap = 0;  ///< 1-based; a lap not finished counts as the next
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;
  track::WorldCone cone;
};

/// All four wheels leaving the track: when and where (summary.json `off_courses`).
struct OffCourse {
  int lap = 0;
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;
};

/// The latencies a run had, per link (summary.json `delays_s`).
struct RunDelays {
  double steering_s = 0.0, torque_bus_s = 0.0, sensors_s = 0.0;
  double sensors_unstamped_s = 0.0;  ///< the part of sensors_s the estimate's stamp does not show
  double mpc_computation_s = 0.0;  ///< the fixed value, or the median measured solve time
  std::string mpc_mode = "fixed";  ///< "fixed", "measured" or "none" (model plant)
};

/// Where the braking energy went (summary.json `braking`): the motors' regeneration (at the
/// shafts, before the inverters' losses) and the friction brakes' heat, over the whole run.
struct BrakingEnergy {
  double regen_j = 0.0;               ///< sum over the wheels of max(-T_motor w, 0) dt
  double friction_j = 0.0;            ///< sum over the wheels of T_brake |w| dt
  double peak_charge_power_w = 0.0;   ///< the largest net power into the accumulator
  double regenShare_1() const { return regen_j + friction_j > 0.0 ? regen_j / (regen_j + friction_j) : 0.0; }
};

/// A component on the wall clock (summary.json `wall_clock.components`): its deadlines.
struct RealtimeComponent {
  std::string name;
  double period_s = 0.0;
  std::uint64_t ticks = 0, misses = 0;  ///< misses: steps that ended after the next release, releases skipped
  double lateness_p50_s = 0.0, lateness_p99_s = 0.0, lateness_max_s = 0.0;  ///< start after the release
  double compute_p50_s = 0.0, compute_p99_s = 0.0, compute_max_s = 0.0;
};
/// A link between processes (summary.json `wall_clock.links`): its message's stamp to its arrival.
struct LinkLatency {
  std::string name;
  std::uint64_t count = 0;
  double p50_s = 0.0, p99_s = 0.0, max_s = 0.0;
};
/// A process of the stack on the wall clock (codrive drive, codrive plant serve).
struct RealtimeRun {
  std::string process;
  int fifo_priority = 0;  ///< the component threads' SCHED_FIFO priority as asked (0: the normal scheduler)
  std::vector<int> cpus;  ///< the CPUs they were pinned to (empty: not pinned)
  std::vector<RealtimeComponent> components;
  std::vector<LinkLatency> links;
  std::vector<std::string> notes;   ///< what the system did not grant (priority, affinity)
  std::vector<std::string> events;  ///< take-overs and failsafes, each with its time and cause
};

struct RunSummary {
  std::string stack;   ///< "full", "baseline" or "model"
  std::string track;
  std::optional<track::MapReport> map;  ///< the stack's map, when its track is made from cones
  PlantKind plant = PlantKind::kCar;  ///< summary.json plant.kind
  CarParams plant_params;  ///< the four-wheel car's parameters in effect (plant kCar)
  RunDelays delays;
  std::vector<LapRecord> laps;
  double best_lap_s = 0.0, mean_lap_s = 0.0;
  /// Scoring by the rules, against the world's cones and track (all laps, the unfinished too).
  ScoringSettings scoring;
  bool cones_scored = false;  ///< the world has cones (a centre-line track has none to hit)
  std::vector<ConeContact> contacts;
  std::vector<OffCourse> off_courses;
  double best_scored_lap_s = 0.0, mean_scored_lap_s = 0.0;  ///< over the flying laps, as best/mean
  bool left_track = false;
  bool completed = false;       ///< all requested laps driven
  std::string failure;          ///< why the run stopped early ("" if it did not)
  double tro_lap_time_s = 0.0;
  TimingStats mpc;
  int mpc_failures = 0;
  /// MPC steps per SQP outcome, indexed by solver::SqpStatus (summary.json mpc.outcomes)
  std::array<int, solver::kSqpStatusCount> mpc_outcomes{};
  void countMpcOutcome(solver::SqpStatus s) { ++mpc_outcomes[static_cast<std::size_t>(s)]; }
  double mpc_qp_iterations_mean = 0.0;  ///< QP iterations per MPC step (summary.json mpc)
  int mpc_qp_iterations_max = 0;
  TimingStats llc;
  int emergency_activations = 0;   ///< times the safety layer took over
  double emergency_time_s = 0.0;
  std::string emergency_cause = "none";  ///< why the safety layer first took over (TakeOver)
  double final_speed_mps = 0.0;          ///< the car's true speed at the end of the run
  double sim_time_s = 0.0, wall_time_s = 0.0, realtime_factor = 0.0;
  double max_ay_mps2 = 0.0, max_ax_mps2 = 0.0, min_ax_mps2 = 0.0;
  BrakingEnergy braking;                     ///< the four-wheel car's (plant "car")
  double yaw_rate_rms_error_radps = 0.0;     ///< |r_target - r| over the run
  double yaw_rate_rms_relative_1 = 0.0;      ///< relative to the RMS of the target
  double max_slip_ratio_1 = 0.0;             ///< above 3 m/s
  double slip_band_fraction_1 = 0.0;         ///< share of wheel samples inside the TC band
  double max_abs_n_excess_m = 0.0;
  std::vector<LogRow> log;
  std::vector<MpcStepRecord> mpc_steps;
  std::optional<RealtimeRun> wall_clock;  ///< a process on the wall clock (summary.json `wall_clock`)
  void finalise();  ///< best/mean over the flying laps (2..N), left_track
  /// The end of a run: laps and body excess from the monitor (the unfinished lap included),
  /// each lap's cones hit, off-courses and scored time (from contacts, off_courses and scoring,
  /// set before), MPC timing, simulated and wall time; then finalise().
  void close(const LapMonitor& monitor, std::vector<double> mpc_times_s, double sim_time_s, double wall_time_s);
};

}  // namespace codrive::sim
