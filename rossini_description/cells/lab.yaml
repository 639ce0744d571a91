# lab: UNIMORE lab bench, a UR10e and one operator sharing a workbench (USB packaging, shapes, weights).
# Source: thesis §4.3.1 (Tables 4.1-4.3, three areas, Fig. 4.4 and 4.5). It is the same bench as §2.7
# (Fig. 2.4), but chapter 2 numbers the tasks differently: see lab_ch2.yaml.
# The thesis gives no dimensions. Everything below is ASSUMED unless a table is quoted:
#   - workbench 2.0 x 1.0 m, top at z = 0.90 m; world origin = centre of the bench at floor level,
#     +y = robot side, -y = operator side (the operator stands at y = -0.85, 0.35 m from the front edge).
#   - UR10e bolted on the back edge of the bench at (0, 0.40, 0.90), yawed +pi/2. rossini's ur10e base_link is
#     UR's DH base frame, so at shoulder_pan = 0 the arm points along base_link -x, which here is world -y,
#     toward the operator.
#   - magnetic gripper (the thesis picks shapes "with the magnets", §2.7), TCP 0.12 m beyond tool0.
#     Goals are pre-grasp (0.15 m above), grasp, pre-place, place, with the tool pointing down. They
#     were solved with the kinematics of rossini_description/urdf/ur10e.urdf.
#   - weights: k_i1 = 9 (Table 2.2) is read as about 9 kg, so a steel cylinder r 0.05 m, 0.15 m tall.
#   - §4.3.1 replaced the RS4 with an OptiTrack system (wristbands on both wrists). Here the simulated RS4
#     uses four depth cameras high in the corners of the bench.
# Planning data, Table 4.3 (used by the scaling layer, not by this file): a_max = -3.71 m/s^2,
# T_r = 0.002 s, C = 0.21 m, Z_d = 0, Z_r = 0.01 m, |qdot| <= 3.14 rad/s, |qddot| <= 6.28 rad/s^2.
cell:
  name: lab
  description: "UNIMORE lab bench (thesis 4.3.1): UR10e and one operator share a workbench with a USB packaging area (robot incapable), a shapes pick&place area and a weights pick&place area."
  frame: world
  bounds: {min: [-1.6, -1.6, 0.0], max: [1.6, 1.4, 2.6]}   # [m] RS4 voxel map extent (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3 (the UR10e of the lab, section 4.3.1).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: ur10e
    base_pose: {xyz: [0.0, 0.40, 0.90], rpy: [0.0, 0.0, 1.5708]}   # [m],[rad] on the back edge of the bench (assumed)
    home: [-0.397, -2.034, 1.933, -1.470, -1.571, 0.000]   # [rad] tool 0.55 m above the bench centre, pointing down

static_geometry:
  - {id: bench_top, type: box, size: [2.0, 1.0, 0.05], pose: {xyz: [0.0, 0.0, 0.875], rpy: [0, 0, 0]}}    # top at z = 0.90 (assumed)
  - {id: bench_leg_1, type: cylinder, radius: 0.03, length: 0.85, pose: {xyz: [0.95, 0.45, 0.425], rpy: [0, 0, 0]}}
  - {id: bench_leg_2, type: cylinder, radius: 0.03, length: 0.85, pose: {xyz: [-0.95, 0.45, 0.425], rpy: [0, 0, 0]}}
  - {id: bench_leg_3, type: cylinder, radius: 0.03, length: 0.85, pose: {xyz: [0.95, -0.45, 0.425], rpy: [0, 0, 0]}}
  - {id: bench_leg_4, type: cylinder, radius: 0.03, length: 0.85, pose: {xyz: [-0.95, -0.45, 0.425], rpy: [0, 0, 0]}}

areas:   # Table 4.2 "Area" column; the layout (USB left, shapes centre, weights right) is assumed. The thesis
         # has no access zoning for the lab, so every area is shared (the robot is simply never given T1-T3).
  - {id: 1, name: "USB packaging", access: shared, min: [-1.00, -0.42, 0.90], max: [-0.60, 0.05, 1.40]}
  - {id: 2, name: "shapes pick&place", access: shared, min: [-0.25, -0.42, 0.90], max: [0.25, 0.10, 1.40]}
  - {id: 3, name: "weights pick&place", access: shared, min: [0.58, -0.42, 0.90], max: [0.98, 0.05, 1.45]}
  # Why 0.33-0.35 m between areas: the schedules run the robot in area 2 while the operator works in area 1 or 3,
  # so his wrists (work_at: area centre +- 0.12 m +- the motion) must stay outside the robot's Table 4.3 protective
  # distance (C + Z_r = 0.22 m beyond both shells) at the nearest shape. Robot goals reach at most 1.14 m from the base.

cameras:   # ASSUMED placement: four corners at 2.5 m, all looking at the bench centre
  - {name: cam_nw, position: [-1.5, 1.3, 2.5], look_at: [0.0, -0.15, 0.95], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_ne, position: [1.5, 1.3, 2.5], look_at: [0.0, -0.15, 0.95], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_sw, position: [-1.5, -1.5, 2.5], look_at: [0.0, -0.15, 0.95], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_se, position: [1.5, -1.5, 2.5], look_at: [0.0, -0.15, 0.95], width: 320, height: 240, horizontal_fov: 1.2, rate: 24.0, min_range: 0.3, max_range: 6.0}

objects:   # sizes assumed; size = full extents [m] (for cylinders: [diameter, diameter, height], axis = local z)
  - {id: usb_key_1, type: box, size: [0.06, 0.02, 0.01], pose: {xyz: [-0.90, 0.00, 0.905], rpy: [0, 0, 0]}, area: 1}
  - {id: usb_key_2, type: box, size: [0.06, 0.02, 0.01], pose: {xyz: [-0.80, 0.00, 0.905], rpy: [0, 0, 0]}, area: 1}
  - {id: usb_key_3, type: box, size: [0.06, 0.02, 0.01], pose: {xyz: [-0.70, 0.00, 0.905], rpy: [0, 0, 0]}, area: 1}
  - {id: usb_box_1, type: box, size: [0.08, 0.08, 0.04], pose: {xyz: [-0.90, -0.30, 0.92], rpy: [0, 0, 0]}, area: 1}
  - {id: usb_box_2, type: box, size: [0.08, 0.08, 0.04], pose: {xyz: [-0.80, -0.30, 0.92], rpy: [0, 0, 0]}, area: 1}
  - {id: usb_box_3, type: box, size: [0.08, 0.08, 0.04], pose: {xyz: [-0.70, -0.30, 0.92], rpy: [0, 0, 0]}, area: 1}
  - {id: shape_circle, type: cylinder, size: [0.08, 0.08, 0.03], pose: {xyz: [-0.15, -0.02, 0.915], rpy: [0, 0, 0]}, area: 2}
  - {id: shape_cross, type: box, size: [0.08, 0.08, 0.03], pose: {xyz: [-0.05, -0.02, 0.915], rpy: [0, 0, 0]}, area: 2}
  - {id: shape_square, type: box, size: [0.07, 0.07, 0.03], pose: {xyz: [0.05, -0.02, 0.915], rpy: [0, 0, 0]}, area: 2}
  - {id: shape_u, type: box, size: [0.08, 0.06, 0.03], pose: {xyz: [0.15, -0.02, 0.915], rpy: [0, 0, 0]}, area: 2}
  - {id: shape_board, type: box, size: [0.42, 0.12, 0.03], pose: {xyz: [0.0, -0.30, 0.915], rpy: [0, 0, 0]}, area: 2}   # one slot per shape, at the x of the shape
  - {id: weight_1, type: cylinder, size: [0.1, 0.1, 0.15], pose: {xyz: [0.68, -0.02, 0.975], rpy: [0, 0, 0]}, area: 3}
  - {id: weight_2, type: cylinder, size: [0.1, 0.1, 0.15], pose: {xyz: [0.88, -0.02, 0.975], rpy: [0, 0, 0]}, area: 3}
  - {id: weight_target_1, type: box, size: [0.12, 0.12, 0.01], pose: {xyz: [0.68, -0.32, 0.905], rpy: [0, 0, 0]}, area: 3}
  - {id: weight_target_2, type: box, size: [0.12, 0.12, 0.01], pose: {xyz: [0.88, -0.32, 0.905], rpy: [0, 0, 0]}, area: 3}

tasks:   # Table 4.1 and 4.2 (task ids of chapter 4). Goals are [rad] ur10e joints: pre-grasp, grasp, pre-place, place.
  # T1-T3 packaging USB key: w_R = 1000, so the robot cannot do them.
  - task: 1
    robot: arm
    area: 1
    robot_capable: false
    goals: []
    human_location: [-0.80, -0.85, 0.0]
  - task: 2
    robot: arm
    area: 1
    robot_capable: false
    goals: []
    human_location: [-0.80, -0.85, 0.0]
  - task: 3
    robot: arm
    area: 1
    robot_capable: false
    goals: []
    human_location: [-0.80, -0.85, 0.0]
  - task: 4   # pick&place circular shape: shape_circle -> its slot on shape_board
    robot: arm
    area: 2
    goals:
      - [-0.744, -1.977, 2.348, -1.942, -1.571, 0.000]
      - [-0.744, -1.773, 2.535, -2.333, -1.571, 0.000]
      - [-0.457, -1.491, 1.895, -1.975, -1.571, 0.000]
      - [-0.457, -1.353, 2.039, -2.257, -1.571, 0.000]
    human_location: [0.0, -0.85, 0.0]
  - task: 5   # pick&place cross shape
    robot: arm
    area: 2
    goals:
      - [-0.544, -2.031, 2.375, -1.914, -1.571, 0.000]
      - [-0.543, -1.827, 2.570, -2.314, -1.571, 0.000]
      - [-0.322, -1.514, 1.920, -1.977, -1.571, 0.000]
      - [-0.322, -1.373, 2.066, -2.263, -1.571, 0.000]
    human_location: [0.0, -0.85, 0.0]
  - task: 6   # pick&place square shape
    robot: arm
    area: 2
    goals:
      - [-0.306, -2.031, 2.375, -1.914, -1.571, 0.000]
      - [-0.306, -1.827, 2.570, -2.314, -1.571, 0.000]
      - [-0.179, -1.514, 1.920, -1.977, -1.571, 0.000]
      - [-0.179, -1.374, 2.066, -2.263, -1.571, 0.000]
    human_location: [0.0, -0.85, 0.0]
  - task: 7   # pick&place U shape
    robot: arm
    area: 2
    goals:
      - [-0.058, -1.977, 2.348, -1.942, -1.571, 0.000]
      - [-0.058, -1.773, 2.535, -2.332, -1.571, 0.000]
      - [-0.034, -1.491, 1.895, -1.975, -1.571, 0.000]
      - [-0.034, -1.353, 2.039, -2.257, -1.571, 0.000]
    human_location: [0.0, -0.85, 0.0]
  - task: 8   # pick&place weight: weight_1 -> weight_target_1
    robot: arm
    area: 3
    goals:
      - [0.798, -1.402, 1.627, -1.796, -1.571, 0.000]
      - [0.798, -1.315, 1.802, -2.058, -1.571, 0.000]
      - [0.580, -1.085, 1.184, -1.670, -1.571, 0.000]
      - [0.580, -1.029, 1.367, -1.909, -1.571, 0.000]
    human_location: [0.78, -0.85, 0.0]
  - task: 9   # pick&place weight: weight_2 -> weight_target_2
    robot: arm
    area: 3
    goals:
      - [0.946, -1.110, 1.237, -1.698, -1.571, 0.000]
      - [0.946, -1.048, 1.415, -1.938, -1.571, 0.000]
      - [0.731, -0.782, 0.687, -1.476, -1.571, 0.000]
      - [0.731, -0.771, 0.930, -1.730, -1.571, 0.000]
    human_location: [0.78, -0.85, 0.0]
