# Monte Carlo study (codrive study): how the stack copes with model mismatch. Each run perturbs
# the PLANT (the vehicle file's sim: section, the four-wheel car) and leaves the planning model
# (the other sections, identified from the nominal plant) as it is, so the controllers face a car
# that is not the one they were tuned and identified on. Every range is drawn uniformly and
# independently per run, min to max. `_rel_1`: a relative change (0.10 = +10 %).
perturbation:
  mass_rel_1:               # [1] chassis.mass_kg x (1 + u): ballast, driver, battery state
    min: -0.10
    max: 0.10
  yaw_inertia_rel_1:        # [1] chassis.yaw_inertia_kgm2 x (1 + u): mass distribution, the
    min: -0.15              #     least known of the identified parameters
    max: 0.15
  peak_friction_rel_1:      # [1] tyre D (peak friction), both directions x (1 + u): surface,
    min: -0.10              #     temperature, wear
    max: 0.10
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
# MPC -> LLC latency: fixed = the vehicle file's sim.delays.mpc_computation_s on every run
# (reproducible: a run's result does not depend on the machine's load), off = no latency.
mpc_computation_delay: fixed
