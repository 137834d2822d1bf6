# codrive low-level control tuning. Vehicle data (mass, geometry, torque and steering limits)
# come from the vehicle file; this file holds gains only. Every key is required and carries its
# unit (_1: dimensionless); all values must be positive except where noted.
#
# Sections: full (the paper's LLC, 200 Hz), baseline (the paper's baseline LLC, 200 Hz),
# motor (motor controller with traction control, 1 kHz).

full:
  delay_shift_s: 0.06            # >= 0; targets taken at t + shift on the nominal car: the system
                                 # delay, so the car reaches the MPC's state on time: 10 ms
                                 # estimator latency, 20 ms steering dead time and about 30 ms of
                                 # the steering actuator's second-order response (2 zeta / omega_n)
                                 # (chosen by study against 50 ms: nominal flying lap 24.15 against
                                 # 24.42 s on the default circuit, and a perturbed car that ran
                                 # 1 m wide at 50 ms stays on the track)
                                 # With the adaptive_delay_shift aid (config/stacks.yaml) the
                                 # shift moves with the delays measured online: the steering lag
                                 # (steering command -> measured angle) and the estimate's age
                                 # (its time stamp against the LLC's clock): shift =
                                 # delay_shift_s + (lag - steering_lag_reference_s) + (age -
                                 # estimate_age_reference_s). A car's steering dead time is known
                                 # only roughly (30 ms more of it turns the car in 30 ms late in
                                 # every corner), and the MPC plans from the estimate as if it
                                 # were current, so its plan runs late by the estimate's age
  estimate_age_reference_s: 0.005 # the age delay_shift_s is tuned for: the nominal car's estimate
                                 # is 5 ms old by its stamp (10 ms sensor latency, 5 ms of it
                                 # before the stamp: the sensors' own sampling and filtering)
  steering_lag_reference_s: 0.066 # the lag delay_shift_s is tuned for: the nominal car's measured
                                 # lag (20 ms dead time + the servo's response + the 5 ms the
                                 # angle's stamp hides); also the estimate until the steering has
                                 # moved enough to tell the candidates apart
  steering_lag_min_s: 0.02       # candidate lags from min to max in steps (a bank of pure delays)
  steering_lag_max_s: 0.12
  steering_lag_step_s: 0.005     # 5 ms: the LLC period; a parabola refines between candidates
  steering_lag_memory_s: 10.0    # forgetting time of each candidate's squared error: many corners
  steering_lag_min_contrast_1: 1.0  # the worst candidate's error at least twice the best one's
  steering_lag_min_spread_rad: 0.005  # and their RMS difference above the angle sensor's noise
                                 # (2 mrad) before the estimate replaces the reference
  fallback_decel_mps2: 5.0       # slow-down past the end of the last MPC trajectory: firm but
                                 # well inside the grip (about 0.3 of the tyre limit)
  fallback_stop_speed_mps: 1.0   # the slow-down fades out below this speed: stop, never reverse
  yaw_kp_nm_per_radps: 5000.0    # tau_z per rad/s of yaw-rate error at the reference loop delay;
                                 # with I_z = 110 kg m^2 a crossover of 45 rad/s: fast against
                                 # mismatch, 43 degrees of phase margin at 18 ms
                                 # With the yaw_gain_schedule aid (config/stacks.yaml):
  yaw_reference_delay_s: 0.018   # the yaw loop's delay that gain is for: 10 ms sensor latency,
                                 # 3 ms torque bus, 5 ms motor current loop. The gain scales with
                                 # reference / (actuation + measured estimate age), never above
                                 # itself
  yaw_actuation_delay_s: 0.026   # what the estimate's age does not show, at its worst: torque bus
                                 # (6 ms), motor response (10 ms) and sensing before the stamp
                                 # (10 ms). At the nominal 10 ms age the gain is 2500 N m s, 30
                                 # degrees of phase margin at the 45 ms loop delay a slow car can
                                 # have; with the nominal 13 ms here, cars in the study's ranges
                                 # limit-cycled at 6 Hz (+-1800 N m) on the wet
  yaw_full_gain_below_mps: 17.0  # above this speed the gain falls as 1 / v_x (2500 N m s at 34 m/s):
                                 # the tyres' yaw damping falls as 1 / v_x, and at the full gain a
                                 # car 10 % lighter in yaw than its model limit-cycled at 4 Hz on the
                                 # straight (+-3000 N m of yaw moment, no torque left to brake).
                                 # Study, default circuit, 20 perturbed cars x 3 laps: 20/20 on track
                                 # (mean best lap 24.13 s) against 18/20 without the fall (24.15 s)
  accel_kp_nm_per_mps2: 20.0     # total torque per m/s^2 error; about 0.4 of m_eq R = 51 N m, so
                                 # the loop on the noisy IMU a_x stays damped at 200 Hz
  accel_ki_nm_per_mps: 200.0     # integral time kp/ki = 0.1 s: removes mass/drag mismatch in a
                                 # fraction of a second
  accel_kd_nms_per_mps2: 0.1     # small: a_x answers the torque at once, so D adds loop gain;
                                 # the feed-forward already handles target changes
  accel_d_filter_time_s: 0.02    # derivative low-pass against IMU noise
  roll_speed_band_mps: 0.5       # rolling resistance feed-forward fades in over this speed
  steer_kp_1: 0.5                # steering delay compensation, per rad of shaft-angle error
  steer_kd_s: 0.02               # per rad/s of rate error; near the steering time constant
  load_filter_time_s: 0.02       # low-pass on a_x, a_y for the load-transfer estimate
  min_load_fraction_1: 0.02      # floor of each wheel's estimated load (fraction of static)

baseline:                        # the paper's baseline (vazquez2020's LLC): the MPC's first
                                 # input held until the next solve (no up-sampling, no delay
                                 # shift: its MPC starts from the state predicted over the
                                 # latency instead, planning/state_predictor)
  fallback_decel_mps2: 5.0       # slow-down when no plan covers the time (none arrived): the
                                 # full LLC's, firm but well inside the grip
  fallback_stop_speed_mps: 1.0   # the slow-down fades out below this speed: stop, never reverse
  yaw_kp_nm_per_radps: 2000.0    # tau_z per rad/s of error from the steering-based target; lower
                                 # than the full LLC's 5000: r = v delta / (L + K_us v^2) is only
                                 # the steady-state yaw rate, so in every transient (turn-in, the
                                 # held steps of delta) a high gain would fight the car's own yaw
  understeer_gradient_rads2pm: 0.001  # >= 0; K_us in r = v delta / (L + K_us v^2): a nearly
                                 # neutral Formula Student car
  load_filter_time_s: 0.02       # low-pass on a_x, a_y for the load-transfer estimate (as full)
  min_load_fraction_1: 0.02      # floor of each wheel's estimated load (fraction of static)

motor:
  traction_control: true         # true or false
  slip_ratio_max_1: 0.12         # band edges near the tyre's force peak (Magic Formula B = 12.56,
  slip_ratio_min_1: -0.12        # C = 1.38 peaks at a slip ratio of about 0.12); min is negative
  slip_speed_min_mps: 1.0        # floor of the slip-ratio denominator: band of +-0.12 m/s wheel
                                 # surface speed at standstill
  kp_nm_per_mps: 200.0           # torque cut per m/s above the band; with R/I_w = 0.58 1/(N m s)
                                 # the wheel speed settles in about 10 ms
  ki_nm_per_m: 4000.0            # integral time 50 ms: holds a spinning wheel on the band edge
