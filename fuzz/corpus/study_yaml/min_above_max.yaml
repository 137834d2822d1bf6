perturbation:
  mass_rel_1: {min: 0.1, max: -0.1}
mpc_computation_delay: fixed
