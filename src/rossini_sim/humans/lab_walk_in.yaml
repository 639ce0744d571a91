# Sample human script for cells/lab.yaml (schema: rossini_sim/README.md): the operator walks in from
# outside the monitored volume to the front of the bench, works at area 1 (USB packaging) and leaves.
start: {position: [-2.4, -1.3], yaw: 0.0}    # [m] outside the lab bounds (x < -1.6)
seed: 1
variation: 0.1                               # speeds and durations vary by +-10 % with the seed
segments:
  - {type: walk_to, point: [-0.80, -0.85], speed: 1.2}                                   # task 1-3 human_location
  - {type: work_at, area: 1, duration: 20.0, motion: {amplitude: 0.05, period: 2.0}}    # packaging motion
  - {type: stand, duration: 1.0}
  - {type: leave, point: [-2.4, -1.3], speed: 1.2}
