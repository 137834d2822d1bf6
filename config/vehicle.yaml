# identify: Planning sections (tyre, aero, chassis.yaw_inertia_kgm2) identified by `codrive identify` from manoeuvres driven on this file's sim: plant, estimator in the loop (noise on, seed 1): ramp_steer_10mps, ramp_steer_14mps, ramp_steer_18mps, ramp_steer_22mps, yaw_moment_ramp_steer_10mps, yaw_moment_ramp_steer_14mps, yaw_moment_ramp_steer_18mps, sine_steer_14mps, full_acceleration, coast_down
# identify: validated on the held-back slalom_15mps
# identify: (input file: config/vehicle.yaml; see identify.json for the confidence intervals)
# codrive default vehicle: a four-wheel-drive electric Formula Student car.
#
# The plant (section sim:) is the published parameter set of AMZ's "gotthard" (2018) as
# configured in AMZ's own simulator (AMZ-Racing/fssim: fssim_description/cars/gotthard/config/
# car.yaml and distances.yaml, MIT licence), the closest public relative of the paper's car
# "pilatus driverless", with what the bicycle model leaves out (per-wheel tyres with load
# sensitivity and relaxation, roll and pitch, actuators, estimator). Actuator limits are the
# paper's: four wheel-hub motors, +-375 N m per wheel, 38.4 kW each. Steering limits follow a
# typical FS steering rack (EPFL Racing Team, tudoroancea/brains2: car_constants.yaml). Every key
# carries its unit (_1: dimensionless).
#
# Sections: chassis (measured: weighed and surveyed), tyre and aero (identified from the plant by
# `bash scripts/identify_bundled.sh`), limits, friction_ellipse (planning model); sim (the
# four-wheel simulator's own richer parameter set, read by nothing but the simulator).

chassis:
  mass_kg: 190.0              # gotthard without driver
  yaw_inertia_kgm2: 115.533   # identified (gotthard's published figure: 110)
  lf_m: 0.765                 # CoG to front axle (wheelbase 1.53 m, 50/50 split)
  lr_m: 0.765                 # CoG to rear axle
  corner_length_m: 1.45       # L_c: CoG to the furthest body corner, longitudinal
  corner_width_m: 0.70        # W_c: CoG to the furthest body corner, lateral
  wheel_radius_m: 0.231       # dynamic tyre radius (gotthard)
  wheel_inertia_kgm2: 0.4     # per wheel, incl. motor and gearbox (gotthard)
  track_width_m: 1.2          # wheel joints at y = +-0.6 m (gotthard)
  cog_height_m: 0.262         # gotthard

tyre:                         # simplified Magic Formula per axle, normalised by the axle load
  front:
    pacejka_b_1: 12.1706      # identified; the plant's tyre: gotthard B 12.56
    pacejka_c_1: 1.53131      # identified; the plant's tyre: gotthard C 1.38
    pacejka_d_1: 1.50621      # identified: the axle's peak friction (the tyre's 1.6 less load sensitivity)
  rear:
    pacejka_b_1: 12.7376      # identified
    pacejka_c_1: 1.35271      # identified
    pacejka_d_1: 1.77056      # identified: above the tyre's 1.6, as the model splits downforce by
                              # the axle distances (50/50) where the plant's rear takes 55 %

aero:
  lift_coeff_ns2pm2: 1.20763  # identified; downforce = C_l v_x^2 (plant: gotthard's 1.9032, whose
                              # grip the model's rear D partly carries)
  drag_coeff_ns2pm2: 0.598436 # identified; drag = C_d v_x^2 acting on the model's mass (plant: 0.7 on
                              # its mass plus the wheels' spin inertia)
  rolling_resistance_n: 157.105 # identified; C_r0 (plant: 180 N, on the same equivalent mass)

limits:
  fm_max_n: 3246.0            # motor force per axle: 2 x 375 N m / 0.231 m
  fm_min_n: -3246.0           # regenerative braking at the same torque
  power_max_w: 80000.0        # FS accumulator limit (80 kW) below the motors' 4 x 38.4 kW
  motor_power_max_w: 38400.0  # per wheel-hub motor (pilatus), e.g. in regenerative braking
  delta_max_rad: 0.5          # road-wheel steering angle
  dfm_max_nps: 30000.0        # motor force rate per axle
  ddelta_max_radps: 1.0       # steering rate (FS steering rack)
  mtv_max_nm: 800.0           # torque-vectoring yaw moment the wheels can add while they also
                              # brake or drive (a plan using 1500 N m swings the yaw rate faster
                              # than the car follows into a braking zone)

friction_ellipse:             # (rho_long F_M)^2 + F_y^2 <= (lambda D F_N)^2, front and rear
  rho_long_1: 1.0
  lambda_1: 0.75              # usable share of the peak: what the car reaches when braking and
                              # cornering overlap (load transfer, load sensitivity, combined slip);
                              # its steady skidpad alone gives about 0.85

# The four-wheel simulator's own parameter set (read only by the simulator, src/sim). It repeats
# the chassis figures on purpose: the plant and the planning model are separate descriptions of
# the car, and the gap between them is the model mismatch the low-level controller hides.
sim:
  chassis:
    mass_kg: 190.0              # gotthard without driver
    yaw_inertia_kgm2: 110.0     # gotthard
    lf_m: 0.765                 # wheelbase 1.53 m, 50/50 weight split
    lr_m: 0.765
    track_front_m: 1.2          # gotthard, wheel joints at y = +-0.6 m
    track_rear_m: 1.2
    cog_height_m: 0.262         # gotthard
  wheels:
    radius_m: 0.231             # dynamic rolling radius (gotthard)
    inertia_kgm2: 0.4           # per wheel incl. motor and gearbox (gotthard)
  suspension:                   # sprung mass rolling and pitching on springs and dampers (no
                                # public gotthard figures: engineering estimates for an FS car)
    unsprung_mass_kg: 48.0      # 4 x 12 kg: wheel, tyre, upright, brake and the hub motor with
                                # its gearbox (in-wheel drive makes the corners heavy)
    roll_inertia_kgm2: 20.0     # sprung 142 kg about its CoG: m (w^2 + h^2) / 12 of a 1.2 m x
                                # 0.5 m box
    pitch_inertia_kgm2: 55.0    # from the car's I_z = 110: less the corners' 48 (0.765^2 + 0.6^2)
                                # = 45 and the sprung width term 142 (1.2^2 - 0.5^2) / 12 = 14
    roll_stiffness_front_nm_per_deg: 150.0  # springs only, k_w t^2 / 2 per axle: wheel rates
    roll_stiffness_rear_nm_per_deg: 220.0   # ~11.9 / 17.5 kN/m, ride 2.9 Hz front / 3.5 Hz rear
                                # (the rear stiffer: flat ride, and 40 % front roll stiffness
                                # frees the front on turn-in while torque vectoring holds the
                                # rear); roll mode 4.4 Hz about the roll axis
    roll_damping_ratio_1: 0.7   # racing dampers near critical for the body, soft for the road
    pitch_stiffness_nm_per_deg: 600.0  # the same springs in pitch: 2 (k_wf l_f^2 + k_wr l_r^2),
                                # pitch mode 3.7 Hz about the pitch centre
    pitch_damping_ratio_1: 0.7
    roll_centre_height_front_m: 0.03  # FS double wishbones: a few cm above the ground, rising
    roll_centre_height_rear_m: 0.05   # to the rear (roll axis 4 cm high, 23 cm below the sprung
                                      # CoG, which sits at 0.2725 m above the unsprung 0.231 m)
    pitch_centre_height_m: 0.04 # ~15 % anti-dive / anti-squat (h_pc / h_s)
  aero:
    drag_coeff_ns2pm2: 0.7      # drag = C_d v_x^2 (gotthard), acting at the CoG
    lift_coeff_ns2pm2: 1.9032   # downforce = C_l v_x^2 (1.22 * 2.6 * 0.6, gotthard)
    balance_front_1: 0.45       # downforce share on the front axle: rear-biased, a stable car under braking
    rolling_resistance_n: 180.0 # C_r0 (gotthard), a resisting moment split over the four wheels
  tyre:                         # Magic Formula per wheel, normalised by load
    longitudinal:               # slip ratio
      b_1: 12.56                # gotthard B
      c_1: 1.38                 # gotthard C (the source's -1.38 is its slip-angle sign)
      d_1: 1.6                  # peak friction at the nominal load
      e_1: -0.58                # gotthard E
    lateral:                    # slip angle in rad
      b_1: 12.56
      c_1: 1.38
      d_1: 1.6
      e_1: -0.58
    nominal_load_n: 600.0       # F_z0 where the friction is D: static 466 N plus downforce at
                                # 17 m/s, the typical racing load of one wheel
    load_sensitivity_1: -0.1    # friction falls 10 % per nominal load of extra load: FS slicks
                                # on the TTC rig lose ~8-10 % of mu per 600 N around this load
                                # (-0.12 costs 0.2 m/s^2 on the skidpad)
    slip_speed_floor_mps: 1.0   # slip denominators never below this (standstill start)
    relaxation_length_long_m: 0.15  # sigma_kappa = C_Fkappa / c_x: slip stiffness ~28 F_z over
                                # the carcass's longitudinal stiffness (~90 kN/m at 466 N); about
                                # half the lateral one, as the carcass is stiffer along the wheel
    relaxation_length_lat_m: 0.3    # sigma_alpha = C_Falpha / c_y: cornering stiffness 12.9 kN/rad
                                # (B C D at 466 N) over ~45 kN/m lateral carcass stiffness of a 10"
                                # FS tyre; 1.3 wheel radii, below a road tyre's 0.5-1 m
    relaxation_blend_speed_mps: 2.0  # below this the force slip fades to the kinematic slip: the
                                # low-speed case, where a transient tyre would rock the car on
                                # its carcass at a stop (the steady model's slip floor damps it)
  powertrain:
    motor_torque_max_nm: 375.0  # per wheel (pilatus)
    motor_power_max_w: 38400.0  # per motor (pilatus); constant power above 102 rad/s
    wheel_speed_max_radps: 200.0  # 46 m/s at the tyre
    torque_time_constant_s: 0.005 # inverter current loop
    battery_power_max_w: 80000.0  # Formula Student accumulator limit on drive power
    regen_fade_speed_radps: 2.0 # regenerative torque fades out below this
    charge_power_max_w: 40000.0 # net power the accumulator accepts while braking, half the 80 kW
                                # it may deliver: cells take far less charge than discharge
                                # current; a ~7 kWh pack of high-power cells accepts ~5-6 C in
                                # short charging pulses (35-42 kW), less when full or cold. The
                                # motors' braking beyond it goes to the friction brakes (brakes:)
    hydraulic_brakes: false     # autonomous mode: the stack asks torques only, no brake pressure
                                # (the blend below still brakes beyond the charge limit)
  brakes:                       # hydraulic brakes, by wire: each wheel's caliper takes the part of
                                # its motor's braking torque the accumulator refuses (the blend:
                                # the realised braking torque is the one requested); the pressure
                                # request acts only with hydraulic_brakes: true
    pressure_max_pa: 1.0e7      # 100 bar
    torque_per_pressure_nm_per_pa: 2.0e-4  # all four wheels: 2000 N m at 100 bar (600 N m a
                                # front wheel, 400 a rear one: above a motor's 375 N m)
    bias_front_1: 0.6
    time_constant_s: 0.03       # first-order pressure build-up, of the blend's torque too: a
                                # brake-by-wire unit's 30 ms against the inverters' 5 ms
  steering:                     # the actuator; its dead time is delays.steering_s
    rate_max_radps: 1.0         # FS steering rack at the road wheels
    angle_max_rad: 0.5          # road-wheel angle at the end stops
    natural_frequency_radps: 50.0  # second-order response, time constant near 0.02 s
    damping_ratio_1: 0.8
    ackermann_1: 1.0            # full Ackermann (0 = parallel steer)
  sensors:                      # estimator errors; its latency is delays.sensors_s
    noise_pos_m: 0.02
    noise_yaw_rad: 0.005
    noise_vel_mps: 0.05
    noise_yaw_rate_radps: 0.01
    noise_acc_mps2: 0.2
    noise_delta_rad: 0.002
    noise_ddelta_radps: 0.02
    noise_omega_radps: 0.2
    velocity_filter_time_s: 0.02  # first-order lag of the v_x, v_y estimate: a fused IMU /
                                # optical-sensor / wheel-speed estimate smooths over ~20 ms
    vx_bias_sigma_mps: 0.03     # v_x bias, 1 sigma: wheel-radius and optical-sensor scale
                                # errors of ~0.2 % at racing speed
    vy_bias_sigma_mps: 0.07     # v_y bias, 1 sigma: v_y is the least observable state (sideslip
                                # from a few tenths of a degree of sensor misalignment or IMU
                                # bias integrated between corrections), so it drifts most
    bias_correlation_time_s: 8.0  # the biases wander on the scale of a lap segment (5-10 s)
    yaw_rate_bias_radps: 0.0    # constant biases beside the drifting ones (gyro calibration,
    vy_bias_mps: 0.0            # sensor misalignment, accelerometer offset and mounting pitch):
    ax_bias_mps2: 0.0           # none on the bundled car; axes of codrive study
    noise_enabled: true
  delays:                       # every latency of the closed loop, one per link [s]
    sensors_s: 0.01             # plant -> estimate: sensor sampling, transport and fusion
    sensors_unstamped_s: 0.005  # the part of sensors_s the estimate's time stamp does not show
                                # (0 to sensors_s): the estimator stamps with the time of its
                                # newest measurement as it knows it, but the sensors' own
                                # sampling and filtering and the fusion happen before that
                                # (an IMU's and an optical speed sensor's internal filters, a
                                # GNSS fix's age): about half of the 10 ms on an FS car
    steering_s: 0.02            # LLC -> steering actuator: bus and the actuator's controller
    torque_bus_s: 0.003         # motor controller -> inverters: a 1 Mbit/s CAN frame every
                                # 1 ms plus the inverter's input cycle, 2-5 ms on FS cars
    mpc_computation_s: 0.005    # MPC -> LLC: the plan leaves after its solve (median solve
                                # time of the bundled MPC near 2-4 ms, with margin); used with
                                # --mpc-delay fixed (default), measured uses each solve's time
  integration:
    substeps_1: 1               # plant substeps per 1 ms step (wheel spin is implicit)
