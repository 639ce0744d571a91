# mobile_cbf: human-led collaborative transportation with a UR10e on a MiR100 under CBF constraints
# (human follow, safety, base orientation, manipulability).
# Source: thesis §6.2.5 (Fig. 6.11-6.13), with the model of §6.2.2 and §6.2.4.
# Model: mir100_ur10e. The text says "MIR100, a differential-drive collaborative mobile base", and §6.2.4 adds the
# orientation CBF with I-O state feedback linearisation because of the non-holonomic constraint.
# Goal vectors are [base_x m, base_y m, base_yaw rad, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2,
# wrist_3 rad] in world (base_pose is the identity).
# In the experiment the operator leads and the robot follows inside a sphere of radius R(t) around the human wrist.
# R(t) is changed by voice (Alexa), and the weights are w_m >> w_b while approaching and beta = 1. So the goals
# below are the NOMINAL q_des waypoints of the transport, not a hard-coded motion.
# Fig. 6.11/6.12 are not in the text, so the following is ASSUMED:
#   - floor 9 x 7 m. The robot starts at the origin and the operator starts near it, both far from the load.
#   - the load is a 1.0 x 0.3 x 0.15 m box on a 0.7 m pick table at (3.0, 2.0). It goes to a 0.7 x 0.5 m place stand
#     at (5.41, -1.29), turned -0.52 rad (-30 deg) along the gripper-to-operator line where his walk
#     (rossini_bringup/launch/cbf/human_transport.yaml) leaves the load: the robot trails him in line, so the load
#     arrives along his path (laid out from the runs of session 30). The robot grips one end (0.15 m from it) and the
#     operator holds the other end. The load overhangs the stand 0.35 m at the robot's end: the gripper works 0.45 m
#     from the base's centre, less than a full table's depth, and the stand keeps 0.14 m from the base's corner.
#   - the arm mount comes from urdf/mir100_ur10e.urdf (arm_base_link 0.352 m up; shoulder_pan = 0 = platform forward).
#     Gripper TCP 0.15 m beyond tool0, pointing down.
#   - tracking: 8 OptiTrack Prime^x at 240 Hz in the thesis (robot link at 500 Hz). Here the RS4 uses six depth cameras.
cell:
  name: mobile_cbf
  description: "CBF-based human-led mobile collaboration (thesis 6.2.5): UR10e on a differential-drive MiR100 helps the operator pick, carry and place a long load."
  frame: world
  bounds: {min: [-1.5, -3.5, 0.0], max: [7.5, 3.5, 3.0]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3 (the UR10e on the base; chapter 6 gives no other values).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: mir100_ur10e
    base_pose: {xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}   # root of the planar base joints = world
    home: [0.000, 0.000, 0.000, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]   # at the start, arm folded

static_geometry:
  - {id: pick_table, type: box, size: [1.2, 0.6, 0.7], pose: {xyz: [3.0, 2.0, 0.35], rpy: [0, 0, 0]}}
  - {id: place_table, type: box, size: [0.7, 0.5, 0.7], pose: {xyz: [5.41, -1.29, 0.35], rpy: [0, 0, -0.52]}}

areas:   # (assumed)
  - {id: 1, name: "pick station", access: shared, min: [1.8, 0.6, 0.0], max: [4.2, 2.6, 2.0]}
  - {id: 2, name: "place station", access: shared, min: [4.3, -2.6, 0.0], max: [6.7, -0.6, 2.0]}
  - {id: 3, name: "start", access: shared, min: [-1.0, -1.2, 0.0], max: [1.0, 1.0, 2.0]}

cameras:   # ASSUMED placement, 2.9 m high along the two long walls
  - {name: cam_nw, position: [-1.4, 3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_n, position: [3.0, 3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_ne, position: [7.4, 3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_sw, position: [-1.4, -3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_s, position: [3.0, -3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_se, position: [7.4, -3.4, 2.9], look_at: [3.0, 0.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}

objects:
  - {id: load, type: box, size: [1.0, 0.3, 0.15], pose: {xyz: [3.0, 1.85, 0.775], rpy: [0, 0, 0]}, area: 1}
  - {id: load_place_target, type: box, size: [1.0, 0.3, 0.005], pose: {xyz: [5.25, -1.16, 0.7025], rpy: [0, 0, -0.52]}, area: 2}

tasks:   # the phases of Fig. 6.12
  - task: 1   # approach and pick the load together (Fig. 6.12a-b), then lift it (Fig. 6.12c-d)
    robot: arm
    area: 1
    goals:   # at the pick table, facing it | pre-grasp | grasp the robot-side end | lift with the operator
      - [2.650, 1.200, 1.571, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]
      - [2.650, 1.200, 1.571, -0.289, -1.696, 1.383, -1.258, -1.571, 0.000]
      - [2.650, 1.200, 1.571, -0.289, -1.740, 1.810, -1.641, -1.571, 0.000]
      - [2.650, 1.200, 1.571, -0.289, -1.667, 1.264, -1.168, -1.571, 0.000]
    human_location: [3.5, 1.3, 0.0]   # at the other end of the load
  - task: 2   # carry the load to the place table and place it (Fig. 6.12e-h)
    robot: arm
    area: 2
    goals:   # underway, load lifted | at the place table, pre-place | place | release and retreat | fold
      - [4.000, 0.000, -0.900, -0.289, -1.667, 1.264, -1.168, -1.571, 0.000]
      - [4.430, -0.950, -0.990, -0.288, -1.667, 1.264, -1.168, -1.571, 0.000]
      - [4.430, -0.950, -0.990, -0.288, -1.740, 1.810, -1.641, -1.571, 0.000]
      - [4.430, -0.950, -0.990, -0.288, -1.696, 1.383, -1.258, -1.571, 0.000]
      - [4.430, -0.950, -0.990, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]
    human_location: [5.9, -1.3, 0.0]
