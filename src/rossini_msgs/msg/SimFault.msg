# A fault of the simulated hardware that the simulator plays on request (fault campaigns, issue 21 item 1).
# Only the simulator subscribes to it; no layer may.
Header header                        # stamp = start of the fault (sim time); 0: when it is received
string target                        # a camera of the cell (its depth camera), a robot of the cell (its joint states), "human" (the tracker's skeleton) or "clock" (sim_clock)
uint8 FREEZE=0                       # the sensor repeats its last message with new stamps (camera, tracker)
uint8 SILENCE=1                      # the sensor publishes nothing (camera clouds; joint states: the robot still moves); clock: /clock stalls
uint8 NAN_VALUES=2                   # NaN positions (joint states, skeleton)
uint8 DELAY=3                        # each message arrives `delay` seconds after it was taken, stamped when it was taken (camera)
uint8 UNKNOWN_FRAME=4                # messages in a frame that no transform leads to (camera cloud, skeleton)
uint8 kind
float64 duration                     # [s] of sim time; clock SILENCE: of wall time (sim time stands still)
float64 delay                        # [s] DELAY only: how late each message arrives
