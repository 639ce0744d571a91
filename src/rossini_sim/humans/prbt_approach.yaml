# prbt_bench (thesis 3.5, first part, Fig. 3.5b and 3.7): the operator starts far in front of the robot (world -x),
# walks slowly toward the front of the sweep and stops where the robot is slowed down, never blocked.
# Geometry: the flange sweeps a half circle r = 0.44 m at z = 1.10 m through (-0.44, 0); the wrist (link_5,
# ~0.07 m radius) is the robot's front at x ~ -0.51. Standing at x = -0.945 his torso shell passes ~0.23 m from the
# wrist, just outside the protective separation distance (C + Z_d + Z_r = 0.22 m for a standing human). With the
# PRBT's SSM parameters (config/flexible_execution.yaml: a = 1.54 m/s^2, T_r = 50 ms) v_max (eq. 3.14) falls below
# the wrist's speed toward him within ~0.19 m of that: the robot slows down while it moves toward him and goes
# at full speed again once it moves away.
start: {position: [-2.6, 0.0], yaw: 0.0}
segments:
  - {type: stand, duration: 4.0}                      # nominal execution first (Fig. 3.5a, 3.6)
  - {type: walk_to, point: [-0.945, 0.0], speed: 0.25}  # slow approach
  - {type: stand, duration: 120.0}                    # stays
