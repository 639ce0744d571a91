# Opening of the operator's script for the Datalogic use case (schema: src/rossini_sim/README.md). The operator
# starts outside the monitored volume (cell bounds x >= -1.5 m), so that RS4 learns the empty cell first; from
# then on human_sim follows the scheduler (~follow_tasks) to each task's human_location.
start: {position: [-2.2, -0.8], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
