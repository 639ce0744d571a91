# ima: IMA workshop. A mobile manipulator fetches a raw-material reel from the warehouse and loads it onto an
# automatic machine; the operator changes the gripper fingers first and fixes the reel afterwards.
# Source: thesis §4.3.4 (Tables 4.10 and 4.11, Fig. 4.18-4.21).
# Robot: the thesis uses a MiR500 carrying two UR10e: a Robotiq 3F removes the empty reel, and a Zimmer pneumatic
# gripper with reel-size fingers loads the new one. It is modelled as ONE mir100_ur10e (the loading arm), as
# instructed. The removal of the empty reel by the second arm is not modelled. Goal vectors are
# [base_x m, base_y m, base_yaw rad, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3 rad].
# base_x/base_y/base_yaw are in world, because base_pose is the identity.
# Fig. 4.18/4.19 are not in the text, so the layout and sizes are ASSUMED:
#   - workshop floor 11 x 9 m. The robot parks at the origin, where the operator changes the fingers (T1).
#   - warehouse: a 2.0 x 0.6 x 0.7 m rack at (7.0, 3.3), with reels (r 0.30 m, 0.15 m thick) lying flat on it.
#   - machine: a 3.0 x 1.2 x 1.8 m block at (7.0, -3.2) with a horizontal unwinder spindle (axis along y,
#     r 0.04 m) sticking 0.35 m out of the centre of its front face at (7.0, -2.6, 1.0).
#   - the arm mount comes from urdf/mir100_ur10e.urdf (arm_base_link 0.352 m up, yawed pi, so at
#     shoulder_pan = 0 the arm points forward along the platform +x). The Zimmer TCP
#     is 0.15 m beyond tool0 and grips the reel core from above 3 cm deep. For loading, the reel is turned so
#     that the tool points along -y, onto the spindle.
#   - six depth cameras (the thesis RS4 "monitors the overall workspace", Fig. 4.20): two per station.
cell:
  name: ima
  description: "IMA use case (thesis 4.3.4): mobile manipulator (MiR500 + 2 UR10e, modelled as one mir100_ur10e) picks a reel in the warehouse and loads it on the machine; the operator changes the gripper fingers and fixes the reel."
  frame: world
  bounds: {min: [-1.5, -4.5, 0.0], max: [9.5, 4.5, 3.0]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3 (the thesis gives no values for this cell).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: mir100_ur10e
    base_pose: {xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}   # root of the planar base joints = world
    home: [0.000, 0.000, 0.000, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]   # parked at the origin, arm folded over the platform

static_geometry:
  - {id: warehouse_rack, type: box, size: [2.0, 0.6, 0.7], pose: {xyz: [7.0, 3.3, 0.35], rpy: [0, 0, 0]}}
  - {id: machine, type: box, size: [3.0, 1.2, 1.8], pose: {xyz: [7.0, -3.2, 0.9], rpy: [0, 0, 0]}}
  - {id: unwinder_spindle, type: cylinder, radius: 0.04, length: 0.35, pose: {xyz: [7.0, -2.425, 1.0], rpy: [1.5708, 0, 0]}}
  - {id: finger_table, type: box, size: [0.6, 0.4, 0.8], pose: {xyz: [0.0, -1.3, 0.4], rpy: [0, 0, 0]}}   # spare Zimmer finger sets

areas:   # (assumed)
  - {id: 1, name: "warehouse", access: shared, min: [5.7, 1.9, 0.0], max: [8.3, 3.7, 2.2]}
  - {id: 2, name: "machine", access: shared, min: [5.2, -3.9, 0.0], max: [8.6, -0.7, 2.4]}
  - {id: 3, name: "parking / gripper finger change", access: shared, min: [-1.0, -1.6, 0.0], max: [1.0, 0.8, 2.0]}

cameras:   # ASSUMED placement, 2.9 m high
  - {name: cam_wh_east, position: [9.3, 4.3, 2.9], look_at: [7.0, 3.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_wh_west, position: [4.7, 4.3, 2.9], look_at: [7.0, 3.0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_mc_east, position: [9.3, -0.4, 2.9], look_at: [7.0, -2.2, 0.9], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_mc_west, position: [4.5, -0.4, 2.9], look_at: [7.0, -2.2, 0.9], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_park_north, position: [-1.3, 1.5, 2.9], look_at: [0.0, -0.3, 0.5], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}
  - {name: cam_park_south, position: [-1.3, -2.3, 2.9], look_at: [0.0, -0.3, 0.5], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 8.0}

objects:   # size = full extents [m] (for cylinders: [diameter, diameter, thickness], axis = local z)
  - {id: reel_1, type: cylinder, size: [0.6, 0.6, 0.15], pose: {xyz: [6.6, 3.3, 0.775], rpy: [0, 0, 0]}, area: 1}
  - {id: reel_2, type: cylinder, size: [0.6, 0.6, 0.15], pose: {xyz: [7.4, 3.3, 0.775], rpy: [0, 0, 0]}, area: 1}
  - {id: finger_set, type: box, size: [0.15, 0.10, 0.05], pose: {xyz: [0.0, -1.3, 0.825], rpy: [0, 0, 0]}, area: 3}

tasks:   # Table 4.10/4.11. S_H = {T1, T3}, S_R = {T2}. Precedence T1 -> T2 -> T3.
  - task: 1   # change gripper fingers (human only, w_R = 999): the operator works at the parked robot
    robot: arm
    area: 3
    robot_capable: false
    goals: []
    human_location: [0.0, -0.7, 0.0]
  - task: 2   # load reel. The goals cover the whole task: warehouse pick of reel_1, then load at the machine,
              # which is where the task ends (area 2). Base poses: warehouse (6.6, 2.5, 0), machine (7.0, -1.15, 0).
    robot: arm
    area: 2
    goals:   # drive to warehouse | pre-grasp | grasp | lift | fold | drive to machine | pre-load | load onto spindle | retreat
      - [6.600, 2.500, 0.000, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]
      - [6.600, 2.500, 0.000, 1.399, -1.337, 0.907, -1.142, -1.571, 0.000]
      - [6.600, 2.500, 0.000, 1.399, -1.419, 1.510, -1.662, -1.571, 0.000]
      - [6.600, 2.500, 0.000, 1.399, -1.285, 0.740, -1.026, -1.571, 0.000]
      - [6.600, 2.500, 0.000, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]
      - [7.000, -1.150, 0.000, 0.000, -2.200, 2.200, -1.570, -1.570, 0.000]
      - [7.000, -1.150, 0.000, -2.016, -1.661, 2.138, -3.619, -1.126, 0.000]
      - [7.000, -1.150, 0.000, -1.843, -1.175, 1.566, -3.533, -1.299, 0.000]
      - [7.000, -1.150, 0.000, -2.069, -1.756, 2.218, -3.604, -1.072, 0.000]
    human_location: [6.4, -1.9, 0.0]   # if the operator loaded it: in front of the machine
  - task: 3   # fix the reel to the machine (human only, w_R = 999)
    robot: arm
    area: 2
    robot_capable: false
    goals: []
    human_location: [6.45, -2.2, 0.0]   # beside the loaded reel
