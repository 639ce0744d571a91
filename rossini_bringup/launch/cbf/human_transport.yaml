# The operator of the collaborative transport (thesis 6.2.5, launch/cbf.launch; schema: src/rossini_sim/README.md).
# The thesis gives the phases (Fig. 6.12), not the motions, so these are ASSUMED. launch/cbf/commands.yaml is timed against
# this script (variation 0: every run is the same; human_sim logs when each segment starts). Reach targets beyond his
# arm are clamped into reach by the simulator.
start: {position: [-1.3, -0.7], yaw: 1.3}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 2.0}                               # the controller is off
  - {type: walk_to, point: [-0.8, 1.45], speed: 0.6}           # he walks off past the robot's back; switched on, it turns
  - {type: stand, duration: 0.5}                               # the base catches up
  - {type: walk_to, point: [3.45, 1.45], speed: 0.6}           # to the load along the pick table: the base follows in line
                                                               # behind him (Fig. 6.12a), so it trails at the load's near end
  - {type: walk_to, point: [3.45, 1.55], speed: 0.3}           # he faces the table at the load's far end
  - {type: stand, duration: 0.9}                               # the sphere moves to the end effector (pick)
  - {type: reach, wrist: r, point: [3.64, 2.0, 0.8], speed: 0.12}     # he guides the gripper onto the load (6.12b)
  - {type: stand, duration: 2.0, arms: hold}
  - {type: reach, wrist: r, point: [3.5, 1.8, 0.85], speed: 0.3}     # controller off: he takes his end (6.12c)
  - {type: stand, duration: 1.5, arms: hold}
  - {type: reach, wrist: r, point: [3.5, 1.8, 1.05], speed: 0.1}     # both lift (6.12d)
  - {type: stand, duration: 4.0, arms: hold}                   # R grows, the sphere goes back to his wrist
  - {type: walk_to, point: [3.68, 1.4], speed: 0.15, arms: hold, turn_rate: 1.0}   # carry: he steps off the table away
                                                               # from the robot, slowly, turning at 1 rad/s with the load
                                                               # (at 0.3 m/s and 4 rad/s his shells grew up to 0.047 m
                                                               # into a link of the robot at rest) ...
  - {type: walk_to, point: [5.95, -1.25], speed: 0.5, arms: hold, turn_rate: 1.0}  # ... to the place table, the base
                                                               # follows (6.12e-f)
  - {type: stand, duration: 2.0, arms: hold}
  - {type: reach, wrist: r, point: [5.9, -1.65, 0.92], speed: 0.12}    # both place (6.12g): he lowers his end onto the
                                                                      # stand (cells/mobile_cbf.yaml)
  - {type: stand, duration: 2.0, arms: hold}                   # placed: the controller goes off
  - {type: walk_to, point: [6.6, -0.4], speed: 0.6}            # he lets go and steps back (6.12h)
