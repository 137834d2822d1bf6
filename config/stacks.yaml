# The stacks codrive races: a ladder from the paper's baseline to codrive's full stack
# (docs/stacks.md). llc: paper (TRO and MPC-Curv with M_tv; up-sampled, delay-shifted targets,
# yaw-rate P control, load-proportional split and torque vectoring) or baseline (vazquez2020:
# no M_tv in TRO and MPC-Curv, the MPC's first input held, its start state predicted over the
# latency). aids: codrive's additions beyond the paper, each switchable; the
# paper's two stacks have none. planning_grip_1: the share of the model's usable grip (the vehicle
# file's friction_ellipse.lambda_1) the stack's TRO and MPC-Curv plan with, a margin for a car
# that is not its model; track_margin_m: room kept free at each edge of the map. Both are each
# stack's own tuning, chosen by study on tuning seeds (codrive study, seeds 1000-1019), never the
# reporting seeds.

baseline:                  # the paper's baseline: no M_tv, the earlier LLC
  llc: baseline
  aids: {grip_observer: false, adaptive_delay_shift: false, yaw_gain_schedule: false, cautious_start: false}
  planning_grip_1: 1.0
  track_margin_m: 0.65     # its steering lags its plans into hairpins (no M_tv to turn the car, no delay
                           # compensation): nominal car, 10 laps of the 15 bundled Formula Student
                           # track files, noise seeds 1-3: 0.6 m 35 of 45 runs on track without a
                           # take-over, 0.65 m 42 (0.7 m: FSS 2019's centre-line file has no TRO line)

paper:                     # the paper's full stack, exactly: fixed 60 ms delay shift, fixed yaw
  llc: paper               # gain 5000 N m s (config/llc.yaml full:), as tuned for the nominal car
  aids: {grip_observer: false, adaptive_delay_shift: false, yaw_gain_schedule: false, cautious_start: false}
  planning_grip_1: 0.97
  track_margin_m: 0.6

full:                      # the paper's full stack with codrive's aids
  llc: paper
  aids: {grip_observer: true, adaptive_delay_shift: true, yaw_gain_schedule: true, cautious_start: true}
  planning_grip_1: 0.97
  track_margin_m: 0.6

baseline+aids:             # the baseline with the aids it can have (the grip observer is MPC-level;
  llc: baseline            # the other two adapt the paper's LLC, which the baseline does not have)
  aids: {grip_observer: true, adaptive_delay_shift: false, yaw_gain_schedule: false, cautious_start: true}
  planning_grip_1: 1.0
  track_margin_m: 0.6
