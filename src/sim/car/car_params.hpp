#pragma once
// Parameters of the four-wheel simulator, read from the `sim:` section of the vehicle file.
// Defaults are the bundled car (gotthard chassis and tyre data, pilatus actuator limits); the
// loader requires every key, so these only serve tests and documentation.
#include <string>

namespace codrive::sim {

struct ChassisParams {
  double mass_kg = 190.0;
  double yaw_inertia_kgm2 = 110.0;
  double lf_m = 0.765;            ///< CoG to front axle
  double lr_m = 0.765;            ///< CoG to rear axle
  double track_front_m = 1.2;     ///< left-right wheel distance, front axle
  double track_rear_m = 1.2;      ///< left-right wheel distance, rear axle
  double cog_height_m = 0.262;
  double wheelbase_m() const { return lf_m + lr_m; }
};

struct WheelParams {
  double radius_m = 0.231;        ///< dynamic rolling radius
  double inertia_kgm2 = 0.4;      ///< spin inertia per wheel incl. motor and gearbox
};

/// Sprung mass on the suspension: roll and pitch degrees of freedom (no heave), linear springs and
/// dampers, roll centres per axle and one pitch centre (anti-dive / anti-squat). The unsprung mass
/// (wheels, uprights, hub motors) transfers its load directly at the wheel-centre height.
struct SuspensionParams {
  double unsprung_mass_kg = 48.0;                ///< all four corners, part of chassis.mass_kg
  double roll_inertia_kgm2 = 20.0;               ///< sprung mass about its own CoG
  double pitch_inertia_kgm2 = 55.0;              ///< sprung mass about its own CoG
  double roll_stiffness_front_nm_per_deg = 150.0;///< springs (and anti-roll bar), front axle
  double roll_stiffness_rear_nm_per_deg = 220.0; ///< rear axle
  double roll_damping_ratio_1 = 0.7;             ///< of the roll mode (dampers split like springs)
  double pitch_stiffness_nm_per_deg = 600.0;     ///< springs of both axles in pitch
  double pitch_damping_ratio_1 = 0.7;
  double roll_centre_height_front_m = 0.03;
  double roll_centre_height_rear_m = 0.05;
  double pitch_centre_height_m = 0.04;           ///< geometric (anti-pitch) share h_pc / h_s
};

struct AeroParams {
  double drag_coeff_ns2pm2 = 0.7;     ///< drag = C_d v_x^2, acting at the CoG
  double lift_coeff_ns2pm2 = 1.9032;  ///< downforce = C_l v_x^2
  double balance_front_1 = 0.5;       ///< share of the downforce on the front axle
  double rolling_resistance_n = 180.0;///< whole car, split equally as a moment on each wheel
};

/// One direction of the Magic Formula, normalised by load: F / F_z = D sin(C atan(B s - E (B s -
/// atan(B s)))), s = slip ratio (longitudinal) or slip angle in rad (lateral).
struct MagicFormulaParams {
  double b_1 = 12.56;
  double c_1 = 1.38;
  double d_1 = 1.6;   ///< peak friction coefficient at the nominal load
  double e_1 = -0.58;
};

struct TyreParams {
  MagicFormulaParams longitudinal;
  MagicFormulaParams lateral;
  double nominal_load_n = 600.0;       ///< F_z0, where the peak friction is D
  double load_sensitivity_1 = -0.1;    ///< dmu/mu per (F_z - F_z0)/F_z0, negative: grip falls with load
  double slip_speed_floor_mps = 1.0;   ///< floor of the slip denominators (standstill)
  /// Transient slip: d(slip')/dt = (|v_long| + v_floor) / sigma (slip - slip'), per direction.
  double relaxation_length_long_m = 0.15;
  double relaxation_length_lat_m = 0.3;
  /// Below this wheel speed the tyre blends (cosine) to the steady-state slip, the low-speed
  /// case of the transient model: a stop or a launch from rest stays damped.
  double relaxation_blend_speed_mps = 2.0;
};

struct PowertrainParams {
  double motor_torque_max_nm = 375.0;      ///< per wheel, drive and regenerative
  double motor_power_max_w = 38400.0;      ///< per motor; field weakening above T_max / P_max
  double wheel_speed_max_radps = 200.0;    ///< torque fades to zero approaching it
  double torque_time_constant_s = 0.01;    ///< first-order torque response
  double battery_power_max_w = 80000.0;    ///< drive power of all four motors together
  double regen_fade_speed_radps = 2.0;     ///< regenerative torque fades out below this speed
  bool hydraulic_brakes = false;           ///< false: regenerative braking only (autonomous mode)
};

struct BrakeParams {
  double pressure_max_pa = 1.0e7;
  double torque_per_pressure_nm_per_pa = 2.0e-4;  ///< all four wheels together
  double bias_front_1 = 0.6;                       ///< share of the brake torque on the front axle
  double time_constant_s = 0.03;                   ///< first-order pressure build-up
};

/// Steering actuator: request -> rate limit -> second-order position response. Its dead time
/// (bus and actuator controller) is a link delay (LinkDelays::steering_s), not part of the actuator.
struct SteeringParams {
  double rate_max_radps = 1.0;
  double angle_max_rad = 0.5;          ///< road-wheel angle at the rack end stops
  double natural_frequency_radps = 50.0;
  double damping_ratio_1 = 0.8;
  double ackermann_1 = 1.0;            ///< 0 parallel steer, 1 full Ackermann geometry
};

/// What the estimator makes of the (delayed) true state: Gaussian white noise (1 sigma) on every
/// signal, a first-order low-pass lag on the velocities, and slowly drifting velocity biases
/// (Ornstein-Uhlenbeck processes: stationary 1-sigma and correlation time, clamped at 3 sigma).
/// The sensor latency is a link delay (LinkDelays::sensors_s).
struct SensorParams {
  double noise_pos_m = 0.02;
  double noise_yaw_rad = 0.005;
  double noise_vel_mps = 0.05;
  double noise_yaw_rate_radps = 0.01;
  double noise_acc_mps2 = 0.2;
  double noise_delta_rad = 0.002;
  double noise_ddelta_radps = 0.02;
  double noise_omega_radps = 0.2;
  double velocity_filter_time_s = 0.02;  ///< low-pass time constant of the v_x, v_y estimate
  double vx_bias_sigma_mps = 0.03;       ///< stationary 1-sigma of the v_x bias
  double vy_bias_sigma_mps = 0.07;       ///< stationary 1-sigma of the v_y bias
  double bias_correlation_time_s = 8.0;  ///< how slowly the biases drift
  bool noise_enabled = true;           ///< false: the estimate is the delayed truth (no noise,
                                       ///< no bias, no filter lag)
};

/// Every latency of the closed loop, one per link (the `sim: delays:` section). The MPC's
/// computation time is a link delay as well: this fixed value, or the measured solve time.
struct LinkDelays {
  double sensors_s = 0.01;          ///< plant -> estimator output (sensor and estimator latency)
  double steering_s = 0.02;         ///< LLC -> steering actuator (bus and actuator controller)
  double torque_bus_s = 0.003;      ///< motor controller -> inverters (CAN bus)
  double mpc_computation_s = 0.005; ///< MPC -> LLC in the fixed mode (its solve time)
};

struct IntegrationParams {
  int substeps_1 = 1;  ///< plant substeps per step() call (1 kHz calls)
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

}  // namespace codrive::sim
