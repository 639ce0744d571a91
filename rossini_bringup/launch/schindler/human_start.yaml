# The operator's script for the Schindler use case (schema: src/rossini_sim/README.md). He starts outside the
# monitored volume (cell bounds x >= -1.6 m), so that RS4 learns the empty cell first; from then on human_sim
# follows the scheduler (~follow_tasks) to each of his tasks' human_location (T1, T7, T8).
# Between T7 and T8 he has nothing to do while the robot does T3-T6. The thesis does not say what he did, and Fig.
# 4.17 shows the robot's speed scaling against the human-robot distance over the run, so (ASSUMED):
#   - when the robot starts T3 (as he finishes T7) he steps back from the table to wait: standing idle at the table
#     0.64 m from the robot's links he held it at alpha ~0.1 (eq. 3.14 with v_h = 2 m/s), and T3 took 66 s;
#   - when it starts T5 (the frames into the panel) he walks up to its wrist to look (the robot stops), waits and
#     steps back, and when it starts T6 (screwing) he comes closer again, less far in (the robot slows down).
start: {position: [-2.3, -0.85], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
interrupts:
  - when_robot_starts: 3
    segments:
      - {type: walk_to, point: [-1.00, -1.35], speed: 0.8}
  - when_robot_starts: 5
    segments:
      - {type: approach, link: arm/wrist_3_link, speed: 0.5, stop_distance: 0.65}
      - {type: stand, duration: 3.0}
      - {type: walk_to, point: [-1.00, -1.35], speed: 0.8}
  - when_robot_starts: 6
    segments:
      - {type: approach, link: arm/wrist_3_link, speed: 0.4, stop_distance: 1.05}
      - {type: stand, duration: 2.0}
      - {type: walk_to, point: [-1.00, -1.35], speed: 0.8}
