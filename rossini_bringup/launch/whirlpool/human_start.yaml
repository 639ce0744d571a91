# The operator's script for the Whirlpool use case (schema: src/rossini_sim/README.md). He starts outside the
# monitored volume (cell bounds x >= -3.2 m), so that RS4 learns the empty cell first, and waits in the cyan zone
# (human only) 1.6 m from the line while the robot picks the counterweight and inserts it (T1-T4). human_sim
# follows the scheduler (~follow_tasks) to T5's human_location at the machine, where he screws the counterweight.
# The thesis: "After the screwing is completed, the human operator press the button over the gripper and the robot
# release the counterweight going back in the home position", and Fig. 4.13 shows the robot stopped in T6. So
# (ASSUMED timings): when the robot starts T6 he stays 4 s at the machine (the robot is stopped: he is within its
# protective distance), then steps back to his waiting place and the robot goes on.
start: {position: [-3.6, -1.6], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
  - {type: walk_to, point: [0.0, -1.6], speed: 0.8}
interrupts:
  - when_robot_starts: 6
    segments:
      - {type: stand, duration: 4.0}
      - {type: walk_to, point: [0.0, -1.6], speed: 0.6}
