# A mission command (team, remote emergency system -> drive).

uint8 GO=1    # start the mission
uint8 STOP=2  # the rules' emergency stop

# stamp: when the command was given
std_msgs/Header header

uint8 command  # GO or STOP
