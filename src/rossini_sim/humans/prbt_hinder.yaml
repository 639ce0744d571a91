# prbt_bench (thesis 3.5, second part, Fig. 3.5c-d and 3.8): the operator steps up to the front of the robot, arms
# hanging, then works with both hands in the sweep: work_at area 1 puts the wrists at the area centre, 1.0 m high,
# 0.12 m left and right of y = 0 (clamped to his reach: standing at x = -1.25 the hands end around x ~ -0.6,
# z ~ 1.1), i.e. across the flange's half circle (r = 0.44 m, z = 1.10 m) at its midpoint, but far enough from the
# links near the base that a way around exists. The hands go up as the robot starts its third sweep (the driver
# starts task 1 at sim time 3 s; each sweep takes ~3.1 s), planned with the hands down: the horizon check of Alg. 4
# finds the planned sweep colliding with them ahead of the robot, and the dynamic planner replans around them
# (Alg. 5). After 20 s he leaves.
start: {position: [-2.6, 0.0], yaw: 0.0}
segments:
  - {type: stand, duration: 1.0}
  - {type: walk_to, point: [-1.25, 0.0], speed: 0.5}   # arrives at 3.7 s, hands down
  - {type: stand, duration: 5.6}                       # until ~9.3 s
  - {type: work_at, area: 1, duration: 20.0, motion: {amplitude: 0.005, period: 4.0}}   # hands nearly still
  - {type: leave, point: [-2.6, 0.0], speed: 1.0}
  - {type: stand, duration: 120.0}
