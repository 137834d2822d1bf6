# Monte Carlo study (codrive study): how the stack copes with model mismatch. Each run perturbs
# the PLANT (the vehicle file's sim: section, the four-wheel car) and leaves the planning model
# (the other sections, identified from the nominal plant) as it is, so the controllers face a car
# that is not the one they were tuned and identified on. Every range is drawn uniformly and
# independently per run, min to max (--mode corners: at its min or max, docs/study.md).
# `_rel_1`: a relative change (0.10 = +10 %); `_shift_1`: an absolute one of a share or
# coefficient; `_scale_1`: a factor. A range with min == max holds its value on every run.
perturbation:
  mass_rel_1:               # [1] chassis.mass_kg x (1 + u): ballast, driver, battery state
    min: -0.10
    max: 0.10
  yaw_inertia_rel_1:        # [1] chassis.yaw_inertia_kgm2 x (1 + u): mass distribution, the
    min: -0.15              #     least known of the identified parameters
    max: 0.15
  peak_friction_rel_1:      # [1] tyre D (peak friction), both directions x (1 + u): a cold,
    min: -0.35              #     dusty or damp car park or airfield (cold slicks on a damp
    max: 0.10               #     surface lose a third of their grip) to a warm, rubbered-in one
  load_sensitivity_1:       # [1] tyre.load_sensitivity_1 set to u: how fast grip falls with load
    min: -0.25
    max: -0.05
  cog_shift_m:              # [m] CoG moved forward by u (lf - u, lr + u, wheelbase kept): balance
    min: -0.05
    max: 0.05
  lift_rel_1:               # [1] aero.lift_coeff_ns2pm2 x (1 + u): ride height, wing setting
    min: -0.15
    max: 0.15
  steering_dead_time_s:     # [s] delays.steering_s set to u: bus and actuator controller latency
    min: 0.010
    max: 0.050
  sensor_latency_s:         # [s] delays.sensors_s set to u: sensor and estimator latency
    min: 0.005
    max: 0.025
  sensor_unstamped_latency_s:  # [s] delays.sensors_unstamped_s set to u, at most the run's
    min: 0.0                #     sensors_s: the part of the latency the estimate's stamp does
    max: 0.010              #     not show (the sensors' own filtering, the fusion)
  # (the optional map_ ranges, docs/study.md, are drawn here, before the ranges below)
  tyre_b_rel_1:             # [1] tyre B, both directions x (1 + u): the slip stiffness (B C D is
    min: -0.15              #     the cornering stiffness per load) moves with pressure,
    max: 0.15               #     temperature and wear by 10-20 %
  tyre_c_rel_1:             # [1] tyre C, both directions x (1 + u), kept in (1, 2): the curve's
    min: -0.08              #     shape, where it peaks and how it falls beyond; fits of FS tyres
    max: 0.08               #     give 1.3-1.5 (1.27-1.49 here)
  tyre_e_shift_1:           # [1] tyre E, both directions + u (at most 0.99): how sharp the peak
    min: -0.30              #     is, the least determined coefficient of a Magic Formula fit
    max: 0.30
  relaxation_length_long_rel_1:  # [1] tyre.relaxation_length_long_m x (1 + u): the lengths are
    min: -0.30              #     estimates from the carcass stiffness; they grow with load and
    max: 0.50               #     fall with pressure
  relaxation_length_lat_rel_1:   # [1] tyre.relaxation_length_lat_m x (1 + u): as the long one
    min: -0.30
    max: 0.50
  steering_rate_rel_1:      # [1] steering.rate_max_radps x (1 + u): the servo slows with its
    min: -0.30              #     supply voltage and the rack force (grip, caster); a little
    max: 0.10               #     faster on a fresh battery
  steering_bandwidth_rel_1: # [1] steering.natural_frequency_radps x (1 + u): rack and column
    min: -0.30              #     compliance, the servo's position loop
    max: 0.20
  torque_bus_latency_s:     # [s] delays.torque_bus_s set to u: a 1 ms CAN frame plus the
    min: 0.002              #     inverter's input cycle (2-5 ms on FS cars), a missed frame more
    max: 0.006
  motor_time_constant_rel_1:  # [1] powertrain.torque_time_constant_s x (1 + u): 3 to 10 ms, the
    min: -0.40              #     inverters' current loops and their tuning
    max: 1.00
  mpc_computation_time_s:   # [s] delays.mpc_computation_s set to u (with the fixed MPC delay):
    min: 0.002              #     the MPC's median solve of 2-4 ms up to a slow step of 15 ms on a
    max: 0.015              #     loaded computer, within its 25 ms period
  sensor_noise_scale_1:     # [1] every sigma of sensors: (white noise, drifting biases) x u: better
    min: 0.5                #     sensors than assumed to vibration and a poor GNSS fix
    max: 2.0
  yaw_rate_bias_radps:      # [rad/s] sensors.yaw_rate_bias_radps + u: a MEMS gyro's bias left
    min: -0.005             #     after calibration, 0.1-0.3 deg/s
    max: 0.005
  vy_bias_mps:              # [m/s] sensors.vy_bias_mps + u: an optical speed sensor misaligned by
    min: -0.07              #     0.2 deg, at 20 m/s
    max: 0.07
  ax_bias_mps2:             # [m/s^2] sensors.ax_bias_mps2 + u: accelerometer offset and mounting
    min: -0.15              #     pitch (0.9 deg of pitch reads 0.15 m/s^2 of gravity)
    max: 0.15
  aero_balance_shift_1:     # [1] aero.balance_front_1 + u: the centre of pressure moves with ride
    min: -0.05              #     height and pitch (wings near the ground), the wings' settings
    max: 0.05
  drag_rel_1:               # [1] aero.drag_coeff_ns2pm2 x (1 + u): wing angle, cooling drag; as
    min: -0.15              #     uncertain as the lift
    max: 0.15
  charge_power_rel_1:       # [1] powertrain.charge_power_max_w x (1 + u): a full or cold
    min: -0.50              #     accumulator accepts half the charge power, a warm, half-empty
    max: 0.25               #     one a quarter more
# MPC -> LLC latency: fixed = the run's mpc_computation_time_s (reproducible: a run's result does
# not depend on the machine's load), off = no latency.
mpc_computation_delay: fixed
# Seeds kept for tuning (choosing gains, shares, margins on a study): a study on one of them says
# so (study.json settings.seed_purpose: tuning), so tuned results are not reported as evidence.
# Any other seed, the default 1 among them, is a reporting seed.
tuning_seeds:
  min: 1000
  max: 1019
