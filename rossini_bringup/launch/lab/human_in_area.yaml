# The "human inside the area of the next robot task" scenario of the lab demo (issue #8): the operator follows
# the scheduler (~follow_tasks) as in human_start.yaml, but when the robot first starts task 7 (U shape,
# area 2) he steps to the front of area 2 and works inside it for 15 s (rearranging the shapes board), longer
# than the execution layer's give_up_timeout (10 s), then resumes his own task. The robot must not move near him
# (protective separation distance); the task fails and the scheduler gives the robot work in another area.
start: {position: [-2.4, -1.3], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
interrupts:
  - when_robot_starts: 7
    segments:
      - {type: walk_to, point: [0.0, -0.85], speed: 1.0}
      - {type: work_at, area: 2, duration: 15.0, motion: {amplitude: 0.05, period: 2.0}}
