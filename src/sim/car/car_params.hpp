#pragma once
// Parameters of the four-wheel simulator, read from the `sim:` section of the vehicle file (the
// bundled car: gotthard chassis and tyre data, pilatus actuator limits). The structs hold no values
// of their own (NaN, 0): loadCarParams requires every key, so a plant is always a file's car.
#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

namespace codrive::sim {

inline constexpr double kUnsetParam = std::numeric_limits<double>::quiet_NaN();

struct ChassisParams {
  double mass_kg = kUnsetParam;
  double yaw_inertia_kgm2 = kUnsetParam;
  double lf_m = kUnsetParam;            ///< CoG to front axle
  double lr_m = kUnsetParam;            ///< CoG to rear axle
  double track_front_m = kUnsetParam;     ///< left-right wheel distance, front axle
  double track_rear_m = kUnsetParam;      ///< left-right wheel distance, rear axle
  double cog_height_m = kUnsetParam;
  double wheelbase_m() const { return lf_m + lr_m; }
};

struct WheelParams {
  double radius_m = kUnsetParam;        ///< dynamic rolling radius
  double inertia_kgm2 = kUnsetParam;      ///< spin inertia per wheel incl. motor and gearbox
};

/// Sprung mass on the suspension: roll and pitch degrees of freedom (no heave), linear springs and
/// dampers, roll centres per axle and one pitch centre (anti-dive / anti-squat). The unsprung mass
/// (wheels, uprights, hub motors) transfers its load directly at the wheel-centre height.
struct SuspensionParams {
  double unsprung_mass_kg = kUnsetParam;                ///< all four corners, part of chassis.mass_kg
  double roll_inertia_kgm2 = kUnsetParam;               ///< sprung mass about its own CoG
  double pitch_inertia_kgm2 = kUnsetParam;              ///< sprung mass about its own CoG
  double roll_stiffness_front_nm_per_deg = kUnsetParam;///< springs (and anti-roll bar), front axle
  double roll_stiffness_rear_nm_per_deg = kUnsetParam; ///< rear axle
  double roll_damping_ratio_1 = kUnsetParam;             ///< of the roll mode (dampers split like springs)
  double pitch_stiffness_nm_per_deg = kUnsetParam;     ///< springs of both axles in pitch
  double pitch_damping_ratio_1 = kUnsetParam;
  double roll_centre_height_front_m = kUnsetParam;
  double roll_centre_height_rear_m = kUnsetParam;
  double pitch_centre_height_m = kUnsetParam;           ///< geometric (anti-pitch) share h_pc / h_s
};

struct AeroParams {
  double drag_coeff_ns2pm2 = kUnsetParam;     ///< drag = C_d v_x^2, acting at the CoG
  double lift_coeff_ns2pm2 = kUnsetParam;  ///< downforce = C_l v_x^2
  double balance_front_1 = kUnsetParam;       ///< share of the downforce on the front axle
  double rolling_resistance_n = kUnsetParam;///< whole car, split equally as a moment on each wheel
};

/// One direction of the Magic Formula, normalised by load: F / F_z = D sin(C atan(B s - E (B s -
/// atan(B s)))), s = slip ratio (longitudinal) or slip angle in rad (lateral).
struct MagicFormulaParams {
  double b_1 = kUnsetParam;
  double c_1 = kUnsetParam;
  double d_1 = kUnsetParam;   ///< peak friction coefficient at the nominal load
  double e_1 = kUnsetParam;
};

struct TyreParams {
  MagicFormulaParams longitudinal;
  MagicFormulaParams lateral;
  double nominal_load_n = kUnsetParam;       ///< F_z0, where the peak friction is D
  double load_sensitivity_1 = kUnsetParam;    ///< dmu/mu per (F_z - F_z0)/F_z0, negative: grip falls with load
  double slip_speed_floor_mps = kUnsetParam;   ///< floor of the slip denominators (standstill)
  /// Transient slip: d(slip')/dt = (|v_long| + v_floor) / sigma (slip - slip'), per direction.
  double relaxation_length_long_m = kUnsetParam;
  double relaxation_length_lat_m = kUnsetParam;
  /// Below this wheel speed the tyre blends (cosine) to the steady-state slip, the low-speed
  /// case of the transient model: a stop or a launch from rest stays damped.
  double relaxation_blend_speed_mps = kUnsetParam;
};

struct PowertrainParams {
  double motor_torque_max_nm = kUnsetParam;      ///< per wheel, drive and regenerative
  double motor_power_max_w = kUnsetParam;      ///< per motor; field weakening above T_max / P_max
  double wheel_speed_max_radps = kUnsetParam;    ///< torque fades to zero approaching it
  double torque_time_constant_s = kUnsetParam;    ///< first-order torque response
  double battery_power_max_w = kUnsetParam;    ///< drive power of all four motors together
  double regen_fade_speed_radps = kUnsetParam;     ///< regenerative torque fades out below this speed
  /// Net power the accumulator accepts while braking (regeneration less what the other motors
  /// draw at the same time); the motors' braking torque beyond it goes to the friction brakes.
  double charge_power_max_w = kUnsetParam;
  bool hydraulic_brakes = false;           ///< true: the brake pressure request acts too (a driver's
                                           ///< pedal); false: torque requests only (autonomous mode)
};

/// The hydraulic (friction) brakes: they take the part of the motors' braking torque the
/// accumulator cannot accept (the brake-by-wire blend, every wheel) and, with hydraulic_brakes,
/// the brake pressure request. Both build up with the same first-order lag.
struct BrakeParams {
  double pressure_max_pa = kUnsetParam;
  double torque_per_pressure_nm_per_pa = kUnsetParam;  ///< all four wheels together
  double bias_front_1 = kUnsetParam;                       ///< share of the brake torque on the front axle
  double time_constant_s = kUnsetParam;                   ///< first-order pressure build-up
};

/// Steering actuator: request -> rate limit -> second-order position response. Its dead time
/// (bus and actuator controller) is a link delay (LinkDelays::steering_s), not part of the actuator.
struct SteeringParams {
  double rate_max_radps = kUnsetParam;
  double angle_max_rad = kUnsetParam;          ///< road-wheel angle at the rack end stops
  double natural_frequency_radps = kUnsetParam;
  double damping_ratio_1 = kUnsetParam;
  double ackermann_1 = kUnsetParam;            ///< 0 parallel steer, 1 full Ackermann geometry
};

/// What the estimator makes of the (delayed) true state: Gaussian white noise (1 sigma) on every
/// signal, a first-order low-pass lag on the velocities, and slowly drifting velocity biases
/// (Ornstein-Uhlenbeck processes: stationary 1-sigma and correlation time, clamped at 3 sigma).
/// The sensor latency is a link delay (LinkDelays::sensors_s); the part of it the estimate's stamp
/// does not show is LinkDelays::sensors_unstamped_s.
struct SensorParams {
  double noise_pos_m = kUnsetParam;
  double noise_yaw_rad = kUnsetParam;
  double noise_vel_mps = kUnsetParam;
  double noise_yaw_rate_radps = kUnsetParam;
  double noise_acc_mps2 = kUnsetParam;
  double noise_delta_rad = kUnsetParam;
  double noise_ddelta_radps = kUnsetParam;
  double noise_omega_radps = kUnsetParam;
  double velocity_filter_time_s = kUnsetParam;  ///< low-pass time constant of the v_x, v_y estimate
  double vx_bias_sigma_mps = kUnsetParam;       ///< stationary 1-sigma of the v_x bias
  double vy_bias_sigma_mps = kUnsetParam;       ///< stationary 1-sigma of the v_y bias
  double bias_correlation_time_s = kUnsetParam;  ///< how slowly the biases drift
  /// Constant biases (calibration, mounting misalignment), added to the measured yaw rate, v_y
  /// and a_x beside the drifting ones; 0 in the bundled car.
  double yaw_rate_bias_radps = kUnsetParam;
  double vy_bias_mps = kUnsetParam;
  double ax_bias_mps2 = kUnsetParam;
  bool noise_enabled = true;           ///< false: the estimate is the delayed truth (no noise,
                                       ///< no bias of either kind, no filter lag)
};

/// Every latency of the closed loop, one per link (the `sim: delays:` section). The MPC's
/// computation time is a link delay as well: this fixed value, or the measured solve time.
struct LinkDelays {
  double sensors_s = kUnsetParam;          ///< plant -> estimator output (sensor and estimator latency)
  /// The part of sensors_s the estimate's time stamp does not show (sensor-internal sampling and
  /// filtering, fusion): the estimator stamps each estimate with the true sample time plus this,
  /// so a controller reading its age sees sensors_s - sensors_unstamped_s. 0 <= it <= sensors_s.
  double sensors_unstamped_s = kUnsetParam;
  double steering_s = kUnsetParam;         ///< LLC -> steering actuator (bus and actuator controller)
  double torque_bus_s = kUnsetParam;      ///< motor controller -> inverters (CAN bus)
  double mpc_computation_s = kUnsetParam; ///< MPC -> LLC in the fixed mode (its solve time)
};

struct IntegrationParams {
  int substeps_1 = 0;  ///< plant substeps per step() call (1 kHz calls)
};

struct CarParams {
  ChassisParams chassis;
  WheelParams wheels;
  SuspensionParams suspension;
  AeroParams aero;
  TyreParams tyre;
  PowertrainParams powertrain;
  BrakeParams brakes;
  SteeringParams steering;
  SensorParams sensors;
  LinkDelays delays;
  IntegrationParams integration;

  static constexpr double kGravity_mps2 = 9.81;
  /// Longitudinal mass the drive force sees: chassis plus four wheels' I / r^2.
  double equivalentMass_kg() const {
    return chassis.mass_kg + 4.0 * wheels.inertia_kgm2 / (wheels.radius_m * wheels.radius_m);
  }
};

/// Reads and validates the `sim:` section of a vehicle file (the other sections belong to the
/// planning model and are not looked at). Unknown, duplicate, missing, non-numeric or
/// out-of-range keys raise InputError(file, line, message naming the key).
CarParams loadCarParams(const std::string& vehicle_yaml);
/// The same from a vehicle file already read (`path` names it in errors).
CarParams carParamsFrom(const YAML::Node& doc, const std::string& path);
/// The keys of the `sim:` section as full paths ("sim.chassis.mass_kg"): none is a planning model key.
const core::SettingsTable<CarParams>& carParamsTable();

}  // namespace codrive::sim
