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

tyre:                         # simplified Magic Formula per axle, normalised by load
  pacejka_b_1: 12.56          # gotthard B
  pacejka_c_1: 1.38           # gotthard C (fssim writes -1.38 for its slip-angle sign)
  pacejka_d_1: 1.60           # gotthard D = peak friction coefficient

aero:
  lift_coeff_ns2pm2: 1.9032   # downforce = C_l v_x^2 (1.22 * 2.6 * 0.6, gotthard)
  drag_coeff_ns2pm2: 0.7      # drag = C_d v_x^2 (gotthard)
  rolling_resistance_n: 180.0 # C_r0 (gotthard)

limits:
  fm_max_n: 3246.0            # motor force per axle: 2 x 375 N m / 0.231 m
  fm_min_n: -3246.0           # regenerative braking at the same torque
  power_max_w: 153600.0       # 4 x 38.4 kW at the wheels
  delta_max_rad: 0.5          # road-wheel steering angle
  dfm_max_nps: 30000.0        # motor force rate per axle
  ddelta_max_radps: 1.0       # steering rate (FS steering rack)
  mtv_max_nm: 1500.0          # torque-vectoring yaw moment

friction_ellipse:             # (rho_long F_M)^2 + F_y^2 <= (lambda D F_N)^2, front and rear
  rho_long_1: 1.0
  lambda_1: 0.95
