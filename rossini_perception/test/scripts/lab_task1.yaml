# Test script for cells/lab.yaml: the operator steps in to task 1's human_location, works at area 1 for
# exactly t_H = 25 s of task 1 with task 1's own wrist path (no variation: the OE-DTW reference's motion)
# and steps back out. It first stands 5 s (sim time) outside the areas so that the checker's task message
# (latched /cognitive/human_task) reaches human_monitor before the work starts (the checker asserts it did).
start: {position: [-0.80, -1.45], yaw: 1.5708}
seed: 0
variation: 0.0
segments:
  - {type: stand, duration: 5.0}
  - {type: walk_to, point: [-0.80, -0.85], speed: 1.0}
  - {type: work_at, area: 1, duration: 25.0, motion: {task: 1, amplitude: 0.12}}
  - {type: stand, duration: 1.0}
  - {type: leave, point: [-0.80, -1.60], speed: 1.0}
