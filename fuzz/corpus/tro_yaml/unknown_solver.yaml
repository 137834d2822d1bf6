cost: {r_dfm_s2pn2: 1.0e-9, r_ddelta_s2prad2: 0.05, r_mtv_pn2m2: 1.0e-8, q_beta_prad2: 1.0}
limits: {vx_min_mps: 3.0}
initial_guess: {trim: true}
solver:
  name: cplex
  ipopt_fallback: true
