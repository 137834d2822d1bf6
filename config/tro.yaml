# TRO tuning (the paper's offline trajectory optimisation, problem (6)). Units in every key;
# _1 = dimensionless. The grid step is the command line's --ds (0.5 m, the paper's).
cost:                       # J = -s_dot + u^T R u + q_beta (beta_dyn - beta_kin)^2 per stage
  r_dfm_s2pn2: 1.0e-9       # motor-force rate, (N/s)^-2: a 2 kN/s ramp costs 4e-3 per stage
  r_ddelta_s2prad2: 0.05    # steering rate, (rad/s)^-2
  r_mtv_pn2m2: 1.0e-8       # torque-vectoring moment, (N m)^-2
  q_beta_prad2: 1.0         # side-slip regulariser: dynamic against kinematic side slip

limits:
  vx_min_mps: 3.0           # the line stays in the dynamic model's range (low_speed blend below)

integration:                # forward Euler in s, step ds (--ds)
  substeps_below_mps: 10.0  # a stage whose guessed speed v is below this takes m = (this / v)^2
                            # substeps of ds / m: one step of 0.5 m is unstable for the lateral
                            # modes below about 8.6 m/s (their spatial rate grows as 1 / v^2);
                            # 10 makes every stage of the bundled tracks stable (0: off)
  max_substeps_1: 16

initial_guess:
  trim: true                # every stage starts in the model's quasi-steady trim of the speed
                            # profile (false: that profile with zero lateral states). Cone maps
                            # need about half the iterations with it

solver:
  name: codrive             # codrive (the own interior-point method, solver/ocp_ipm) or ipopt
                            # (the reference); codrive's --solver overrides it
  ipopt_fallback: true      # with codrive: Ipopt solves the problem again when the own solver
                            # ends anywhere but at the optimum, and the status names both
  codrive:                  # the own solver; the values are Ipopt's where the algorithm is
    tolerance_1: 1.0e-8           # scaled optimality error (Ipopt tol)
    constraint_tolerance_1: 1.0e-10  # largest violation at the optimum: tighter than Ipopt's, as
                                  # the defects of an open-loop unstable lap add up when its inputs
                                  # are re-integrated (tro.json accuracy)
    acceptable_tolerance_1: 1.0e-6
    acceptable_iterations_1: 15   # acceptable after this many iterations in a row
    max_iterations_1: 1000
    max_time_s: 120.0
    mu_init_1: 0.1                # first barrier parameter
    bound_push_1: 0.01            # initial point kept this far inside its bounds
    bound_relax_1: 1.0e-8         # bounds relaxed by this relative amount
    threads_1: 2                  # derivative evaluation threads
    print_level_1: 0              # 0 silent, 1 one line per iteration on stderr
  ipopt:
    tolerance_1: 1.0e-8           # Ipopt tol
    constraint_tolerance_1: 1.0e-8  # Ipopt constr_viol_tol
    max_iterations_1: 1000
    max_cpu_time_s: 120.0
    threads_1: 2                  # derivative evaluation threads
    print_level_1: 0              # 0 silent, 5 Ipopt's default log
