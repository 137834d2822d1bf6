# What the low-level controller is to follow (MPC and safety layer -> LLC): the MPC's planned
# trajectory, or the safety layer's emergency stop. Mirrors codrive::sim::TargetsMessage.

# Why the safety layer took over (codrive::sim::TakeOver, same numbers).
uint8 CAUSE_NONE=0                 # the MPC drives
uint8 CAUSE_MPC_FAILURES=1         # the MPC failed too many ticks in a row
uint8 CAUSE_PLAN_LEAVES_TRACK=2    # a plan from a pose inside the track runs the body past the edge
uint8 CAUSE_NON_FINITE_ESTIMATE=3  # the state estimate is not finite
uint8 CAUSE_NO_PLAN=4              # no new plan for too long
uint8 CAUSE_STALE_ESTIMATE=5       # the newest estimate is too old
uint8 CAUSE_ESTIMATE_JUMP=6        # the estimate jumped away from its own motion
uint8 CAUSE_DEPARTS_FROM_PLAN=7    # the car is off its plan and its motion leaves the track
uint8 CAUSE_EMERGENCY_STOP=8       # the mission's emergency stop (the rules' remote stop)
uint8 CAUSE_MISSION_FINISHED=9     # the mission's laps are done: the car stops on the track

# stamp: the MPC tick the targets answer
std_msgs/Header header

bool emergency                # the safety layer has taken over
uint8 cause                   # CAUSE_*
float64 computation_time_s    # the MPC's solve time

# The trajectory: one sample per element, all sequences of one length.
float64[] t_rel_s             # sample times relative to header.stamp, strictly increasing
float64[] ax_mps2             # longitudinal acceleration, body frame
float64[] vx_mps              # longitudinal velocity
float64[] r_radps             # yaw rate
float64[] delta_rad           # road-wheel steering angle
float64[] ddelta_radps        # steering rate
float64[] fm_n                # the planner's motor force per axle
float64[] mtv_nm              # the planner's torque-vectoring moment
