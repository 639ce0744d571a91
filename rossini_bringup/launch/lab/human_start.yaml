# Opening of the operator's script for the lab demo (schema: src/rossini_sim/README.md). The operator starts
# outside the monitored volume, so that RS4 learns the empty cell first; from then on human_sim follows the
# scheduler (~follow_tasks): each human task sends the operator to the task's human_location and area.
start: {position: [-2.4, -1.3], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
