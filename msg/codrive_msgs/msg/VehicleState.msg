# The vehicle's state estimate (estimator or plant -> drive). Mirrors codrive::VehicleState.
# Pose in the inertial frame (header.frame_id), velocities and accelerations in the body frame
# at the centre of gravity, x forward, y left, angles counter-clockwise positive.

# stamp: when the estimate holds (not when it was sent)
std_msgs/Header header

float64 x_m             # position, inertial frame
float64 y_m
float64 psi_rad         # heading, 0 = +x
float64 vx_mps          # longitudinal velocity, body frame
float64 vy_mps          # lateral velocity, body frame (left positive)
float64 r_radps         # yaw rate
float64 ax_mps2         # longitudinal acceleration, body frame (IMU)
float64 ay_mps2         # lateral acceleration, body frame (IMU)
float64 delta_rad       # road-wheel steering angle
float64 ddelta_radps    # its rate
float64[4] omega_radps  # wheel spin speeds, in the order FL FR RL RR
