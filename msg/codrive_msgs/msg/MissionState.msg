# The mission's state (drive -> all), published on every change and at 1 Hz; latched (transient
# local), so a late subscriber gets the current state.

uint8 READY=1      # waiting for GO
uint8 DRIVING=2
uint8 FINISHED=3   # the mission is complete and the car stands
uint8 EMERGENCY=4  # stopped by STOP or by the safety layer; cause says why

# stamp: when the state was entered or last confirmed
std_msgs/Header header

uint8 state            # READY, DRIVING, FINISHED or EMERGENCY
string cause           # why the state was entered ("" when there is nothing to say)
uint32 laps_completed
