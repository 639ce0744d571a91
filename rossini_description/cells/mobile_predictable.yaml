# mobile_predictable: UR10e on a Neobotix MPO-500 that must reach a desired final configuration past two obstacles,
# with a confident or unconfident operator nearby. The predictable dynamic planner uses tubes of radius lambda_h.
# Source: thesis §6.1.4 (Fig. 6.3-6.7, Table 6.1).
# Model: mpo500_ur10e. The MPO-500 has omnidirectional (Mecanum) wheels, and §6.1 models the whole robot as a
# single integrator qdot = u (6.1) on every DOF, base included, which means a holonomic base. §6.2 is the cell
# with the differential-drive MiR100. Goal vectors are
# [base_x m, base_y m, base_yaw rad, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3 rad]
# in world (base_pose is the identity).
# Fig. 6.3/6.7 are not in the text, so the following is ASSUMED:
#   - floor 6.5 x 5 m. The robot starts at the origin facing +x. q_f moves the base 3.0 m along x and 0.3 m along y.
#     tool0 (the arm mount of urdf/mpo500_ur10e.urdf is 0.386 m up, and shoulder_pan = 0 is platform forward)
#     goes from (0.87, 0.17, 0.80) to (3.66, 0.97, 0.77), so its z stays about the same, as in Fig. 6.7.
#     The straight-line distance is 2.9 m,
#     against the 3.83 m path reported for the proposed method.
#   - the two OptiTrack-tracked obstacles are 0.4 x 0.4 x 1.2 m boxes on either side of the straight path, which stays
#     free with the planner's 0.1 m padding (0.22 m to spare; session 17 moved them there: with obstacle_1 at y = 0.35
#     the seeded RRT-Connect path went round it via y = 2.4 m, 6.6 m of base travel that the path simplification
#     kept). They narrow the tubes. For the Table 6.1 comparison with chapter 3 the thesis removed them.
#   - the operator (right wrist tracked, 7 OptiTrack Prime^x at 240 Hz in the thesis) stands in the "human area"
#     (dark red ellipse of Fig. 6.7) beside the path. Here the RS4 uses four corner depth cameras.
#   - UR10e at 500 Hz, MPO-500 at 50 Hz, MILP solved with Gurobi in about 2.5 ms with 4 control points,
#     K^v = I, D^v = 0 (these are not fields of this file).
cell:
  name: mobile_predictable
  description: "Predictable dynamic planner experiment (thesis 6.1.4): UR10e on an omnidirectional Neobotix MPO-500 goes from q_i to q_f past two obstacles while an operator is beside the path."
  frame: world
  bounds: {min: [-1.5, -2.5, 0.0], max: [5.0, 2.5, 3.0]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3 (the UR10e on the base; chapter 6 gives no other values). The nodelets raise T_r to the
#   base's 20 ms command period (rossini_core::ssmForBase).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: mpo500_ur10e
    base_pose: {xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}   # root of the planar base joints = world
    home: [0.000, 0.000, 0.000, 0.000, -1.200, 1.600, -1.970, -1.570, 0.000]   # q_i

static_geometry:
  - {id: obstacle_1, type: box, size: [0.4, 0.4, 1.2], pose: {xyz: [1.6, 1.15, 0.6], rpy: [0, 0, 0]}}
  - {id: obstacle_2, type: box, size: [0.4, 0.4, 1.2], pose: {xyz: [2.2, -1.0, 0.6], rpy: [0, 0, 0]}}

areas:   # (assumed)
  - {id: 1, name: "start (q_i)", access: shared, min: [-0.8, -0.8, 0.0], max: [1.3, 0.9, 2.0]}
  - {id: 2, name: "goal (q_f)", access: shared, min: [2.5, -0.4, 0.0], max: [4.5, 1.6, 2.0]}
  - {id: 3, name: "human area", access: shared, min: [1.0, -2.4, 0.0], max: [2.4, -1.15, 2.2]}

cameras:   # ASSUMED placement, four corners 2.9 m high
  - {name: cam_nw, position: [-1.4, 2.4, 2.9], look_at: [1.75, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_ne, position: [4.9, 2.4, 2.9], look_at: [1.75, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_sw, position: [-1.4, -2.4, 2.9], look_at: [1.75, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_se, position: [4.9, -2.4, 2.9], look_at: [1.75, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}

objects: []   # §6.1.4 handles no parts; the obstacles are static_geometry

tasks:   # one desired final configuration per task (Algorithm 9 gets q_s, q_f, lambda_h). Written as a q_i <-> q_f cycle.
  - task: 1   # reach q_f
    robot: arm
    area: 2
    goals:
      - [3.000, 0.300, 0.000, 0.600, -1.100, 1.500, -1.970, -1.570, 0.000]
    human_location: [1.7, -1.6, 0.0]   # operator in the human area, approaching the path
  - task: 2   # back to q_i
    robot: arm
    area: 1
    goals:
      - [0.000, 0.000, 0.000, 0.000, -1.200, 1.600, -1.970, -1.570, 0.000]
    human_location: [1.7, -1.6, 0.0]
