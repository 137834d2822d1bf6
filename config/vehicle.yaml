# codrive default vehicle: a four-wheel-drive electric Formula Student car.
#
# Chassis, tyre and aero figures are the published parameter set of AMZ's "gotthard" (2018) as
# configured in AMZ's own simulator (AMZ-Racing/fssim: fssim_description/cars/gotthard/config/
# car.yaml and distances.yaml, MIT licence), the closest public relative of the paper's car
# "pilatus driverless". Actuator limits are the paper's: four wheel-hub motors, +-375 N m per
# wheel, 38.4 kW each. Steering limits follow a typical FS steering rack (EPFL Racing Team,
# tudoroancea/brains2: car_constants.yaml). Every key carries its unit (_1: dimensionless).
#
# Sections: chassis, tyre, aero, limits, friction_ellipse (planning model); sim (the four-wheel
# simulator's own richer parameter set, validated by the simulator).

chassis:
  mass_kg: 190.0              # gotthard without driver
  yaw_inertia_kgm2: 110.0     # gotthard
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
    pacejka_b_1: 12.56        # gotthard B
    pacejka_c_1: 1.38         # gotthard C (fssim writes -1.38 for its slip-angle sign)
    pacejka_d_1: 1.60         # gotthard D = peak friction coefficient
  rear:
    pacejka_b_1: 12.56        # gotthard B
    pacejka_c_1: 1.38         # gotthard C
    pacejka_d_1: 1.60         # gotthard D

aero:
  lift_coeff_ns2pm2: 1.9032   # downforce = C_l v_x^2 (1.22 * 2.6 * 0.6, gotthard)
  drag_coeff_ns2pm2: 0.7      # drag = C_d v_x^2 (gotthard)
  rolling_resistance_n: 180.0 # C_r0 (gotthard)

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
  load_transfer:
    time_constant_s: 0.02       # suspension settling of the steady-state load transfer
    roll_stiffness_front_1: 0.4   # share of the lateral load transfer taken by the front axle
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
    nominal_load_n: 600.0       # typical wheel load: static 466 N plus downforce at 17 m/s
    load_sensitivity_1: -0.1    # friction falls 10 % per nominal load of extra load
    slip_speed_floor_mps: 1.0   # slip denominators never below this (standstill start)
  powertrain:
    motor_torque_max_nm: 375.0  # per wheel (pilatus)
    motor_power_max_w: 38400.0  # per motor (pilatus); constant power above 102 rad/s
    wheel_speed_max_radps: 200.0  # 46 m/s at the tyre
    torque_time_constant_s: 0.005 # inverter current loop
    battery_power_max_w: 80000.0  # Formula Student accumulator limit on drive power
    regen_fade_speed_radps: 2.0 # regenerative torque fades out below this
    hydraulic_brakes: false     # autonomous mode: regenerative braking only
  brakes:                       # hydraulic brakes (used only with hydraulic_brakes: true)
    pressure_max_pa: 1.0e7      # 100 bar
    torque_per_pressure_nm_per_pa: 2.0e-4  # all four wheels: 2000 N m at 100 bar
    bias_front_1: 0.6
    time_constant_s: 0.03
  steering:
    delay_s: 0.02               # bus and actuator controller
    rate_max_radps: 1.0         # FS steering rack at the road wheels
    angle_max_rad: 0.5          # road-wheel angle at the end stops
    natural_frequency_radps: 50.0  # second-order response, time constant near 0.02 s
    damping_ratio_1: 0.8
    ackermann_1: 1.0            # full Ackermann (0 = parallel steer)
  sensors:                      # estimator latency and 1-sigma Gaussian noise
    latency_s: 0.01
    noise_pos_m: 0.02
    noise_yaw_rad: 0.005
    noise_vel_mps: 0.05
    noise_yaw_rate_radps: 0.01
    noise_acc_mps2: 0.2
    noise_delta_rad: 0.002
    noise_ddelta_radps: 0.02
    noise_omega_radps: 0.2
    noise_enabled: true
  integration:
    substeps_1: 1               # plant substeps per 1 ms step (wheel spin is implicit)
