# The operator of test/integration.test: outside the monitored volume (x >= -1.5 m) while RS4 learns the cell
# and while the robot is idle and starts its trajectory, then he walks to the first box's end of the table (beside
# the robot's path to that box), works there 4 s and walks out again.
start: {position: [-2.2, -0.8], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 5.0}
  - {type: walk_to, point: [-1.0, -0.75], speed: 1.0}
  - {type: work_at, area: 1, duration: 4.0, motion: {amplitude: 0.05, period: 2.0}}
  - {type: leave, point: [-2.2, -0.8], speed: 1.2}
  - {type: stand, duration: 120.0}
