# The actuator commands (drive -> car). Which fields count is the car's profile: torque at each
# wheel, torque per axle, or speed and acceleration (Ackermann); steering in every profile.

uint8 WHEEL_TORQUES=0  # wheel_torque_nm
uint8 AXLE_TORQUES=1   # axle_torque_nm
uint8 ACKERMANN=2      # speed_mps and acceleration_mps2

# stamp: the time of the torque (or speed) command
std_msgs/Header header

uint8 profile                            # WHEEL_TORQUES, AXLE_TORQUES or ACKERMANN
builtin_interfaces/Time steering_stamp   # the time of the steering command
float64 steering_rad                     # requested road-wheel steering angle
float64[4] wheel_torque_nm               # drive (+) / regenerative (-) torque, FL FR RL RR
float64[2] axle_torque_nm                # front, rear
float64 speed_mps                        # requested longitudinal speed
float64 acceleration_mps2                # requested longitudinal acceleration
