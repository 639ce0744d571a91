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
# R grows before a change of centre that lengthens the distance, and shrinks after one that shortens it, so that
# the end effector is never outside the sphere because of the script.
modes:
  approach: {centre: follow_joint, base_weight: 0.01, arm_weight: 1.0, orientation: true}
  pick:     {centre: end_effector, base_weight: 1.0, arm_weight: 0.01, orientation: false}
  carry:    {centre: follow_joint, base_weight: 0.01, arm_weight: 1.0, orientation: true}
  place:    {centre: end_effector, base_weight: 1.0, arm_weight: 0.01, orientation: false}
load:   # the pictured load while carried (cells/mobile_cbf.yaml object load) [m]
  size: [1.0, 0.3, 0.15]
commands:   # the operator's segments start at (human_sim's log): walk off 2.3 s, approach 6.7-10.9, guide 12.0-15.5,
            # his end 17.0-18.4, lift 19.9-21.1, carry 25.1-32.3, place 34.3-38.5, away 40.5 (+-0.05 s from run to run)
  - {t: 0.0, mode: approach, radius: 1.0}    # the controller starts off (cbf.yaml start_enabled)
  - {t: 4.4, enable: true}                   # "follow me": the base catches up
  - {t: 11.2, mode: pick}                    # he stands at the load: the sphere jumps to the end effector
  - {t: 11.4, radius: 0.15}
  - {t: 16.0, enable: false}                 # he takes his end of the load
  - {t: 18.8, enable: true, load: carried}   # guiding resumes from where the end effector is: both lift
  - {t: 21.4, radius: 1.3}                   # lifted; R grows (2.3 s at 0.5 m/s) ...
  - {t: 24.1, mode: carry}                   # ... before the sphere goes back to his wrist, 0.9 m from the gripper
  - {t: 32.7, mode: place}                   # at the place table
  - {t: 32.9, radius: 0.15}
  - {t: 39.0, enable: false, load: placed}   # placed: the robot holds, he lets go and steps back
