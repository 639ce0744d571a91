# The "human who hinders the robot" scenario of the lab demo (issue #8; thesis 4.3.1 isFA): the operator follows
# the scheduler (~follow_tasks) as in human_start.yaml, but when the robot first starts task 4 (circular shape,
# area 2) he leaves his own task, stands in front of area 2 for 15 s, longer than the execution layer's
# give_up_timeout (launch/lab/execution.yaml, 10 s), and then resumes his task. The robot cannot finish task 4
# while he is there (protective separation distance), so the task fails and the scheduler must react.
start: {position: [-2.4, -1.3], yaw: 0.0}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.0}
interrupts:
  - when_robot_starts: 4
    segments:
      - {type: hinder, point: [-0.10, -0.60], duration: 15.0}
