# prbt_bench: Pilz PRBT on top of a mobile platform, cycling between q_i and q_f while an operator walks up to it.
# Source: thesis §3.5 (Fig. 3.4-3.9): q_i = {1.57, -0.4, 1.17, 0, 1.57, 0}, q_f = {-1.57, -0.4, 1.17, 0, 1.57, 0}.
# The robot has to go from q_i to q_f and back, over and over. The thesis does not say which mobile robot
# carries the PRBT, and gives no dimensions. ASSUMED:
#   - the platform is a 0.99 x 0.66 m box with its top at z = 0.60 m (MPO-500 sized; the platform never moves
#     in §3.5). The PRBT base_link sits at the centre of the top.
#   - with urdf/prbt.urdf, q_i puts the flange at (0, -0.44, 1.10) and
#     q_f at (0, +0.44, 1.10), both pointing down. Sweeping joint_1 in joint space from +1.57 to -1.57 passes
#     through (-0.44, 0, 1.10), so the "front" of the robot, where it moves and where the operator comes
#     closer, is world -x. This matches Fig. 3.7a: the x of the nearest human point in the robot frame grows as
#     the operator approaches. World and robot axes are therefore aligned (base yaw 0).
#   - §3.5 tracked the operator's right arm with 6 OptiTrack Prime^x cameras at 240 Hz. Here the simulated
#     RS4 uses three depth cameras.
#   - the communication with the robot ran at 50 Hz, and the scaling solution was integrated at 20 Hz for position control.
cell:
  name: prbt_bench
  description: "PRBT on a (stationary) mobile platform cycling between q_i and q_f (thesis 3.5); the operator approaches from the front (-x) and hinders the sweep."
  frame: world
  bounds: {min: [-3.0, -2.0, 0.0], max: [1.6, 2.0, 2.6]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: the PRBT of section 3.5, which gives none: a = 1.54 m/s^2 is the flange's deceleration when joint 1
#   brakes at its 3.49 rad/s^2 limit, 0.44 m from the axis in the q_i <-> q_f sweep; T_r = 50 ms, its 20 Hz set-point
#   period; C, Z_d, Z_r of Table 4.3.
  max_deceleration: 1.54            # [m/s^2] a_max, absolute value
  reaction_time: 0.05               # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: prbt
    base_pose: {xyz: [0.0, 0.0, 0.60], rpy: [0.0, 0.0, 0.0]}   # [m],[rad] on top of the platform (height assumed)
    home: [1.570, -0.400, 1.170, 0.000, 1.570, 0.000]   # [rad] q_i

static_geometry:
  - {id: mobile_platform, type: box, size: [0.99, 0.66, 0.60], pose: {xyz: [0.0, 0.0, 0.30], rpy: [0, 0, 0]}}   # assumed size

areas:
  # One shared area in front of the robot. It holds the q_i and q_f flange positions and the half circle
  # (r = 0.44 m, z = 1.10 m) that the flange sweeps between them, plus the space where the operator hinders it.
  - {id: 1, name: "sweep area (front)", access: shared, min: [-1.2, -0.8, 0.6], max: [0.3, 0.8, 1.9]}

cameras:   # ASSUMED placement: two high in the front corners, one behind the platform
  - {name: cam_front_left, position: [-2.9, 1.9, 2.5], look_at: [-0.4, 0.0, 1.0], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_front_right, position: [-2.9, -1.9, 2.5], look_at: [-0.4, 0.0, 1.0], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_back, position: [1.5, 0.0, 2.5], look_at: [-0.2, 0.0, 1.0], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}

objects: []   # §3.5 handles no parts. The tracked wooden rod is the operator's arm, not a scene object.

tasks:   # the endless q_i <-> q_f cycle, written as two tasks
  - task: 1   # q_i -> q_f
    robot: arm
    area: 1
    goals:
      - [-1.570, -0.400, 1.170, 0.000, 1.570, 0.000]
    human_location: [-1.0, 0.0, 0.0]   # operator in front of the platform, in the robot's path
  - task: 2   # q_f -> q_i
    robot: arm
    area: 1
    goals:
      - [1.570, -0.400, 1.170, 0.000, 1.570, 0.000]
    human_location: [-1.0, 0.0, 0.0]
