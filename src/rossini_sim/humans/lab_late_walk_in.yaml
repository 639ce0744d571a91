# Test script for cells/lab.yaml: the operator waits 4 s outside the monitored volume (x < -1.6) while RS4
# learns the background of the empty cell, then walks to the front of the bench and works at area 1.
start: {position: [-2.6, -1.3], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 4.0}
  - {type: walk_to, point: [-0.80, -0.85], speed: 1.2}
  - {type: work_at, area: 1, duration: 60.0, motion: {amplitude: 0.05, period: 2.0}}
