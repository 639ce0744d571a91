# A fault of the simulated hardware that the simulator plays on request (fault campaigns, issue 21 item 1).
# Only the simulator subscribes to it; no layer may.
Header header                        # stamp = start of the fault (sim time); 0: when it is received
string target                        # a camera of the cell (its depth camera) or a robot of the cell (its joint states)
uint8 FREEZE=0                       # the camera repeats its last cloud with new stamps (a frozen sensor)
uint8 SILENCE=1                      # the sensor publishes nothing (camera clouds; joint states: the robot still moves)
uint8 NAN_VALUES=2                   # the joint states carry NaN positions
uint8 kind
float64 duration                     # [s] of sim time
