# prbt_bench (thesis 3.5, last part, Fig. 3.5e-f and 3.9): the operator comes very close to the front of the robot,
# arms hanging, not in the swept volume: at x = -0.90 the nominal sweep passes ~0.19 m from his torso shell, inside
# C + Z_d + Z_r = 0.22 m but clear of a collision (the horizon check, horizon_clearance 0.05 m, does not fire).
# He arrives at ~6.5 s, just after the robot has planned its second sweep (started at ~6.1 s) and before it gets
# near him: v_max toward him (eq. 3.14) drops to 0 as the wrist approaches and alpha falls below alpha_min = 0.2.
# With beta the planner replans from the current configuration around him (Fig. 3.5e, 3.9); with beta_enabled false
# the path leads on toward him and the robot stays where it is until he leaves (Fig. 3.5f), 6 s later (less than
# give_up_timeout, 10 s, so that the task is not aborted).
start: {position: [-2.6, 0.0], yaw: 0.0}
segments:
  - {type: stand, duration: 3.3}
  - {type: walk_to, point: [-1.3, 0.0], speed: 0.8}
  - {type: walk_to, point: [-0.90, 0.0], speed: 0.25}   # slowly at the end: a protective stop while walking in
                                                        # would stop the robot far from him
  - {type: stand, duration: 6.0}
  - {type: leave, point: [-2.6, 0.0], speed: 1.0}
  - {type: stand, duration: 120.0}
