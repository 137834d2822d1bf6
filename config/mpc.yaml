# MPC-Curv tuning (the paper's online NMPC). Units in every key; _1 = dimensionless.
horizon:
  stages_1: 40          # T = 40 (the paper)
  rate_hz: 40.0         # 40 Hz update
  time_scaling_1: 1.5   # sigma: stage = 1.5 / 40 s, horizon 1.5 s (the paper)
  rk2_substeps_1: 3     # RK2 steps per slow stage (the paper: one). One step of 37.5 ms is unstable
                        # for the lateral modes below about 5 m/s (their time constant m v / 2 C_alpha
                        # is 11 ms at 3 m/s; RK2 needs it above half the step): the launch then
                        # crawls at 2-4 m/s for 10-30 s. Three (12.5 ms) are stable from 1.7 m/s
  rk2_substeps_below_mps: 8.0  # a stage is slow when its warm-start speed is below this (margin
                               # over 5 m/s: the plan's speed changes from tick to tick); others
                               # take one RK2 step, a third of the model evaluations
  terminal_n_band_m: 0.0  # the horizon ends within this band around the TRO line (soft)

cost:                   # J = -s_dot + q_n n^2 + u^T R u + q_beta (beta_dyn - beta_kin)^2
  r_dfm_s2pn2: 1.0e-9       # motor-force rate, (N/s)^-2
  r_ddelta_s2prad2: 0.05    # steering rate
  r_mtv_pn2m2: 1.0e-8       # torque-vectoring moment
  q_beta_prad2: 1.0         # side-slip regulariser
  q_n_pm2: 5.0              # path cost on n, the deviation from the TRO line

soft_constraints:       # penalties on violations, so an infeasible linearisation still steers
  track_lin_pm: 100.0
  track_quad_pm2: 1000.0
  ellipse_lin_1: 100.0
  ellipse_quad_1: 1000.0
  terminal_speed_lin_spm: 1000.0
  terminal_speed_quad_s2pm2: 10000.0
  initial_relaxation_stages_1: 0  # a grip row (ellipse, power, slip) the measured state violates
                                  # is relaxed to that excess at stage 0, fading to its bound
                                  # over this many stages
  initial_relaxation_track_stages_1: 0  # the same for the track rows

low_speed:              # kinematic blend of the v_y and r equations for a standing start
  kinematic_below_mps: 1.5
  dynamic_above_mps: 3.0

solver:
  sqp_iterations_1: 1       # real-time iterations per tick (1 = SQP-RTI)
  sqp_iterations_low_speed_1: 2  # below low_speed.dynamic_above_mps: each tick starts from the
                                 # line and the plan changes a lot from tick to tick, which one
                                 # iteration does not follow (a standing start, a recovery);
                                 # a third changed the launch little and took the tick to 5.5 ms
  time_limit_s: 0.006       # the solve's budget, 6 ms of the 25 ms tick (thread CPU time): no SQP
                            # iteration starts after it, and a QP still running then stops there
                            # (deadline: after a full iteration its point is kept, else the tick
                            # falls back to the shifted previous plan). A tick takes 0.5 ms (median)
                            # and at most about 3 ms on a quiet machine (a standing start's two
                            # iterations, the longest QP): the margin is for a slower computer
  computation_delay_s: 0.005  # MPC tick -> its plan acts, as the stack counts on it: within the
                            # budget on this car's computer (median solve 0.5 ms here). The
                            # baseline predicts its initial state over it (from the estimate's
                            # stamp); the simulated car's own delay is sim.delays.mpc_computation_s
  hessian_floor_1: 0.03      # smallest Hessian eigenvalue (scaled variables): a proximal term
  qp_warm_start: false      # true: each QP starts from the previous tick's multipliers and slacks,
                            # shifted with the trajectory. Measured (FSG 2019, 5 laps): 15.5 QP
                            # iterations per tick warm, 9.8 cold from the central path: the
                            # previous tick's duals belong to another linearisation and start
                            # the interior point off-centre
  qp_iterations_1: 100       # a safety net: the deadline bounds the time; a QP stopped by either
                            # is no solution (the tick falls back to the shifted previous plan).
                            # A cold QP takes 8-9 iterations, at most about 32 (10 laps of
                            # FSG 2019 and FSG 2023, both stacks)
  step_tolerance_1: 1.0e-6  # with more than one SQP iteration: stop once the largest scaled step
                            # is below this
  constraint_curvature: true  # the Hessian holds the path constraints' curvature weighted by the
                              # previous QP's multipliers (false: the cost's only, and each step
                              # jumps between vertices of the friction ellipse)
  linearization_threads_1: 2  # threads sharing the stages' linearisation (the caller counts): a
                              # helper woken per tick, stages claimed one at a time, so a helper
                              # that has no core yet never delays the tick. Plans are the same
                              # for any number; the budget above counts the caller's CPU time
  qp_tolerance_1: 1.0e-6    # the QP's stationarity, equality and inequality residuals (relative)
  qp_complementarity_tolerance_1: 1.0e-5  # each multiplier x slack product (absolute). The one that
                                          # binds: the residuals meet 1e-6 earlier. On 263 closed-loop
                                          # QPs 1e-5 takes 8.5 iterations (1e-7: 10.1) and moves the
                                          # applied input by at most 0.006 (scaled) from the exact
                                          # solution; the mean laps of 10-lap runs (three tracks,
                                          # both stacks) moved by at most 0.03 s
  reinit_after_failures_1: 3

emergency:              # the safety layer: when it takes MPC-Curv's place, and the stop it then
                        # plans (along the centre line, braking within the grip, to standstill;
                        # a take-over holds until the car stands: a safe stop ends the run). It
                        # judges from what the car's computer has: the estimate and its stamp, the
                        # plans, its own track and the body's corners. Thresholds tuned on the
                        # nominal car and the study's tuning seeds 1000-1019 (3 laps each on the
                        # default circuit and FSG 2019: 126 laps, no take-over); the margins below
                        # are against the largest value those runs reached
  enabled: true             # false: the MPC's plans pass unjudged (a comparison run only)
  failed_ticks_1: 3         # consecutive failed solves -> take over. <= solver.reinit_after_failures_1:
                            # after 1-2 failures the shifted previous plan (1.5 s long) is still
                            # close to the line; at 3 MPC-Curv gives up its warm start and restarts
                            # from the TRO line (and its failure count from 0), so a 4th never comes
  plan_max_age_s: 0.09      # no new plan for this long -> take over: three MPC ticks (25 ms) missed,
                            # as failed_ticks_1 counts failed ones; a healthy MPC sends every tick
                            # (age 0 in the tuning runs, a failed solve sends its fallback plan)
  predicted_excess_m: 0.3   # body beyond the real edge in the plan's first stages -> take over (only
                            # from an estimated pose inside the track); the plan keeps the track margin
                            # (0.6 m by default) from the edges, so 0.9 m past its own bounds is no plan
                            # to keep
  predicted_stages_1: 12    # judged stages: 12 x 37.5 ms = 0.45 s, the near future a stop can still
                            # change; later stages are re-planned many times before they are reached
  estimate_max_age_s: 0.05  # estimate's stamp older than this on the safety's clock -> take over (its
                            # estimator stopped): the sensors' latency is 5-25 ms, the stamp at most
                            # 5 ms old in the tuning runs; 50 ms is two MPC ticks without news
  estimate_jump_m: 0.3      # estimate this far from where the previous one's own motion (its velocities
                            # and yaw rate) puts it -> take over (a localisation jump); the largest in
                            # the tuning runs was 0.14 m (noise over 25 ms). The jump is taken out of
                            # every later estimate the stop steers on
  tracking_lag_s: 0.5       # the car is judged against the plan made this long ago: each plan starts
                            # from the estimate, so a car that cannot follow its plans shows against an
                            # older one; at 0.2 s a stuck rack or a patch of low grip stays within the
                            # healthy spread, at 0.5 s it leaves it (the plans reach 1.5 s)
  tracking_window_s: 0.1    # ... the plans made over this long then, the car held against the nearest
                            # of them: the baseline's plans differ from tick to tick in tight corners
                            # (0.9 m in n at 0.5 s ahead on FSI), a car that follows one of them
                            # follows its plans; a stuck rack or a loss of grip is off them all
  tracking_n_m: 0.7         # |n| off that plan beyond this -> take over (far off its plan); the tuning
                            # runs reached 0.48 m
  tracking_mu_rad: 0.25     # or |mu| off it beyond this; the tuning runs reached 0.19 rad, a steering
                            # rack stuck at a corner's entry passes 0.25 rad about 1 s later
  tracking_leaving_n_m: 0.6     # |n| off it beyond this while the car's own motion over continue_horizon_s
  tracking_leaving_mu_rad: 0.13 # runs the body more than tracking_leaving_excess_m past the edge, and the stop
                                # runs it less far -> take over. The tuning runs reached 0.44 m and
                                # 0.10 rad while their own motion would leave (a corner's exit held
                                # straight); a 40 % loss of grip at a braking zone passes 0.13 rad
                                # about 0.9 s after it
  continue_horizon_s: 0.5   # the car's own motion, speed and yaw rate held, for this long: where it goes
                            # unless it is steered; as long as the stop needs to turn the car's heading
  tracking_leaving_excess_m: 1.0  # leaving: that motion runs the body this far past the edge. A yaw rate
                            # held through a corner's entry overstates it: the baseline's healthy laps
                            # reach 0.8 m (FSS 2019's last corners, 0.13 rad off its plans); at 40 %
                            # less grip the car is off its plans and runs 2.0 m wide. It costs catches
                            # (docs/safety.md: on a tuning seed 29 of 58, at 0.3 m 44 with 2 false alarms)
  decel_mps2: 8.0           # braking on a straight: two thirds of grip_mps2, firm and regenerative only
  grip_mps2: 12.0           # combined a_x, a_y budget, sqrt(a_x^2 + a_y^2) <= it: the planning model's
                            # usable grip without downforce (lambda D g = 0.75 * 1.6 * 9.81 = 11.8),
                            # so it holds at any speed, with the aero's extra grip as margin
  lateral_accel_mps2: 10.0  # yaw-rate targets keep v r below this; braking takes what the circle leaves
  stop_speed_mps: 1.0       # the braking fades out linearly below this speed: stop without reversing
  horizon_s: 1.5            # the stop's trajectory, as long as an MPC plan
  dt_s: 0.025               # its sample time, the MPC's rate
  gain_n_radpm: 0.15        # steering per metre off the centre line (about 1 s to halve it at 10 m/s)
  gain_mu_1: 0.8            # steering per radian of heading error to the centre line

grip_observer:          # online correction of the model's grip from the IMU (aid grip_observer of
                        # config/stacks.yaml): where the plan or the car is near the plan's limit,
                        # the acceleration planned against the one measured. A car that falls short
                        # gets a smaller lambda (combined) or a larger rho_long (braking); one that
                        # follows earns grip back, never more than the model's
  memory_s: 3.0             # forgetting time of the sums: the last two or three corners, so a wet
                            # patch or a drying line shows within a few corners
  min_weight_s: 0.5         # counted time before the factor moves (one braking zone or corner)
  active_share_1: 0.8       # a tick counts where planned or measured exceeds 80 % of the plan's own
                            # limit at the speed (lambda D F_N / m): the plan uses its grip there
  recovery_per_s: 0.08      # the car following its plan: the factor falls 8 % per counted second, so
                            # a cautious start is back at the model's grip within a dry lap (8-10 s
                            # near the limit on a 24 s lap); a plan probes a wet car's limit by up
                            # to about 14 % before the shortfall shows. Tuned on FSG 2019, FSG 2023
                            # and the default circuit at 0 %, -20 % and -35 % friction (slower
                            # recovery or a shorter memory: 0.1-0.5 s slower dry laps, no safer wet)
  tyre:                     # the surface's grip from the tyres' curve: the IMU's a_y against the planning
                            # model's at the estimated slip angles, before the car reaches its limit
    memory_s: 5.0           # forgetting time: the last few corners
    min_weight_s: 0.5       # counted time before the factor moves
    active_share_1: 0.5     # a tick counts where the model's tyres carry half their peak (D F_N / m)
    max_long_share_1: 0.3   # and |a_x| stays below 0.3 of it: combined slip lowers the lateral force
                            # the model's pure-slip curve gives
    min_speed_mps: 5.0      # and v_x above 5 m/s
    threshold_ratio_1: 0.9  # measured over modelled below 0.9: overall factor 0.9 / ratio. The car the
                            # model was identified on stays above it (3 laps of the default circuit:
                            # median 0.97, 5th percentile 0.89); 25 % less friction reads 0.72
  cautious_start_share_1: 0.7  # aid cautious_start: the first corners at 70 % of the model's grip
                            # (a surface nothing is known of: 35 % less friction leaves the car about
                            # 0.8 of its own limit at this share)
  braking:                  # planned against measured deceleration -> rho_long x factor
    dead_band_1: 0.12       # short of the plan by more than 12 %: the factor rises to what the car
                            # did. Below it lie the friction brakes' lag (the accumulator takes
                            # 40 kW of regeneration, the hydraulic brakes the rest 30 ms late) and
                            # the traction control's slip below the peak on a healthy car
    max_factor_1: 2.0       # at most half the planned longitudinal force: braking on a track 35 %
                            # less grippy, where traction control holds the wheels off the peak
  lateral:                  # planned against measured combined acceleration -> lambda / factor
    dead_band_1: 0.06       # short of the plan by more than 6 %: the factor rises to what the car
                            # did. Below it lie the response's lag and the IMU's noise on a healthy
                            # car (planned over measured on the nominal car: median 0.98, 95th
                            # percentile 1.03 over 3 s windows)
    max_factor_1: 1.6       # at most 38 % less planned grip: a track 35 % less grippy than the
                            # model's, with the combined-slip loss that comes with it
