# What the thesis' operator said to the voice assistant (R(t)) and what the experimenter switched during the
# transport of 6.2.5 (the phase's centre and weights W, the controller on or off), at sim times matched to
# human_transport.yaml. Played by rossini_mobile/scripts/cbf_transport.py (schema in its load_script).
# Weights: "in this approaching phase ... move only the mobile base ... w_m >> w_b"; in the pick "only the mobile
# manipulator is moved" (we read: the arm, w_b >> w_m) "and the CBF ... is initially centered in the robot
# end-effector and follows the human operator movements"; lifting and placing use "the same control". The base
# orientation CBF (6.28) is off while he guides the gripper (the base is not to follow a sphere of 0.2 m). The control
# is off "in the initial phase and while the human operator was picking the load".
# W is 0.01 on what moves and 1 on what waits, small against the slack weights beta = 1 (the thesis' value): with 1
# on what moves the soft follow row's slack was as cheap as the motion, and the end effector trailed 5 cm outside R.
# R grows before a change of centre that lengthens the distance (and before the switch-on: he is 1.24 m from the
# gripper), and shrinks after one that shortens it, so that the end effector is never outside the sphere because of
# the script. (Switched on at R 1.0, the base backed toward him while it turned, and in two of five runs the end
# effector trailed up to 0.105 m outside R as he walked on.)
modes:
  approach: {centre: follow_joint, base_weight: 0.01, arm_weight: 1.0, orientation: true}
  pick:     {centre: end_effector, base_weight: 1.0, arm_weight: 0.01, orientation: false}
  carry:    {centre: follow_joint, base_weight: 0.01, arm_weight: 1.0, orientation: true}
  place:    {centre: end_effector, base_weight: 1.0, arm_weight: 0.01, orientation: false}
load:   # the cell's (cells/mobile_cbf.yaml) load on the pick table and the target it is placed on; the robot grips
        # its -x end 0.15 m in, on the top face: [m] in the load's box frame (where the gripper ends, summary.json)
  object: load
  target: load_place_target
  grip: [-0.35, -0.1, 0.075]
commands:   # the operator's segments start at (human_sim's log): walk off 2.0 s, along the table 6.2-13.3, faces it
            # 13.3-13.6, guide 14.5-17.7, his end 19.7-20.3, lift 21.8-23.1, steps off 27.1-28.9, carry 28.9-35.9, place
            # 37.9-40.7, away 42.7 (+-0.05 s from run to run). Where he leads the gripper is open loop (he cannot see it in a script): the
            # approach brings the end effector to about (2.69, 1.35) m, 0.4 m in front of the grip point, and his
            # guiding reach of about 0.35 m moves it there (summary.json gripper_at_pick)
  - {t: 0.0, mode: approach, radius: 1.3}     # the controller starts off (cbf.yaml start_enabled)
  - {t: 4.4, enable: true}                   # "follow me" (he is passing the robot's back, 1.24 m from the gripper):
                                             # the base turns to him
  - {t: 5.8, radius: 1.0}                    # he stands while the base catches up: the sphere shrinks to its size
  - {t: 13.9, mode: pick}                    # he stands at the load: the sphere jumps to the end effector
  - {t: 14.1, radius: 0.1}
  - {t: 17.6, radius: 0.05, ramp: 0.5}     # "closer": the gripper closes on the point he led it to, gently
                                             # (at 0.5 m/s the arm alone could not keep up and the base helped)
  - {t: 18.9, enable: false}                 # he takes his end of the load
  - {t: 20.8, enable: true, load: carried, radius: 0.05}   # guiding resumes from where the end effector is: both
                                                           # lift (with R 0.15 his 0.125 m lift left the gripper where it was)
  - {t: 23.4, radius: 1.3}                   # lifted; R grows (2.3 s at 0.5 m/s) ...
  - {t: 26.1, mode: carry}                   # ... before the sphere goes back to his wrist, 0.9 m from the gripper
  - {t: 36.1, mode: place}                   # at the place stand
  - {t: 36.3, radius: 0.15}
  - {t: 41.5, enable: false, load: placed}   # placed: the robot holds, he lets go and steps back
