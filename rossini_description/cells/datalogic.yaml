# datalogic: Datalogic test cell. The robot and the operator fill two boxes with four fruit juices each.
# Source: thesis section 4.3.2 (Tables 4.4 and 4.5, Fig. 4.7-4.9). The UR10 of the thesis (velocity controlled at
# 250 Hz) is modelled with the ur10e model (same 1.3 m reach class).
# Datalogic safety cameras at 24 Hz produce the voxel maps and the closest human and robot points.
# Not given in the thesis, so ASSUMED:
#   - table 2.2 x 0.9 m with its top at z = 0.80 m. World origin = table centre at floor level, +y = robot side,
#     -y = operator side (operator at y = -0.80).
#   - UR10e on the back edge at (0, 0.37, 0.80), yawed +pi/2. rossini's ur10e base_link is the UR DH base frame,
#     so shoulder_pan = 0 points the arm along base_link -x = world -y, toward the operator.
#   - both agents fill the same box at the same time (the nominal schedule has T1, T2 for the operator and T3, T4
#     for the robot in one level). Each box is a long tray (1.06 x 0.14 x 0.10 m) across one half of the table:
#     the operator fills it from the table's end (his work area, the area of the box), the robot from the table's
#     centre; a carton goes to the end of whoever moves it. Why so far apart: the ISO/TS 15066 rows of the RS4
#     channel allow no speed toward the operator within about 0.5 m of his voxels (C + Z = 0.22 m, v_h = 2 m/s over
#     T_r + RS4's frame period and age, about 0.09 s, and RS4's 0.087 m quantisation margin, eq. 3.14). In a first
#     layout with one 0.16 m box per level and a 1.6 m table the robot's links came within 0.3 m of the operator's
#     voxels and every robot task ended "alpha is held at 0 by iso:rs4:<link>" (makespan 254 s). Here the axes of
#     the robot's links stay 0.63 m from his wrists at work (tools/datalogic_goals.py prints it).
#   - 200 ml juice cartons 0.063 x 0.04 x 0.105 m. The robot's four cartons of each box stand in a 2 x 2 block at the
#     centre end of the tray, and the robot's task i moves carton i into cell i of a 2 x 2 block at that end of the
#     tray (the operator's cartons are his own and not modelled).
#   - two-finger gripper, TCP 0.15 m beyond tool0 along its z axis, pointing down. It grasps 3 cm below the carton top.
#     Goals: pre-grasp (0.2 m above), grasp, pre-place (0.2 m above), place, solved numerically (position and tool
#     axis; wrist_3 = 0) with the UR10e DH parameters of urdf/ur10e.urdf by tools/datalogic_goals.py.
#   - three safety cameras (the thesis does not give the number): two on the robot's side and one above the table,
#     so that the operator's shadows (occluded voxels RS4 must count as possibly human, section 4.2.1) fall away
#     from the robot rather than across the table toward it (a camera behind the operator held the robot at
#     d_min ~0.35 m from the shadow of his hands while he worked at the table's end).
cell:
  name: datalogic
  description: "Datalogic test cell (thesis 4.3.2): UR10 (ur10e model) and an operator fill box 1 then box 2 with four juice cartons each."
  frame: world
  bounds: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.3, 2.6]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3 (the UR10e; the thesis gives no other values for this cell).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: ur10e
    base_pose: {xyz: [0.0, 0.37, 0.80], rpy: [0.0, 0.0, 1.5708]}   # [m],[rad] (assumed)
    home: [-0.380, -1.991, 1.857, -1.437, -1.571, 0.000]   # [rad] tool 0.55 m above the table centre

static_geometry:
  - {id: table_top, type: box, size: [2.2, 0.9, 0.05], pose: {xyz: [0.0, 0.0, 0.775], rpy: [0, 0, 0]}}   # top at z = 0.80 (assumed)
  - {id: table_leg_1, type: cylinder, radius: 0.03, length: 0.75, pose: {xyz: [1.05, 0.40, 0.375], rpy: [0, 0, 0]}}
  - {id: table_leg_2, type: cylinder, radius: 0.03, length: 0.75, pose: {xyz: [-1.05, 0.40, 0.375], rpy: [0, 0, 0]}}
  - {id: table_leg_3, type: cylinder, radius: 0.03, length: 0.75, pose: {xyz: [1.05, -0.40, 0.375], rpy: [0, 0, 0]}}
  - {id: table_leg_4, type: cylinder, radius: 0.03, length: 0.75, pose: {xyz: [-1.05, -0.40, 0.375], rpy: [0, 0, 0]}}

areas:   # the thesis has no area column for Datalogic: one area per box, the operator's end of the tray (assumed).
         # The job has no areas either (Table 4.5), so the scheduler's isHA/isFA and avoid_areas do not apply: the
         # operator and the robot fill one box together, kept apart by the ISO/TS 15066 rows.
  - {id: 1, name: "first box, operator's end", access: shared, min: [-1.25, -0.42, 0.80], max: [-0.80, -0.14, 1.30]}
  - {id: 2, name: "second box, operator's end", access: shared, min: [0.80, -0.42, 0.80], max: [1.25, -0.14, 1.30]}

cameras:   # ASSUMED placement of the Datalogic safety cameras (24 Hz)
  - {name: cam_nw, position: [-1.4, 1.2, 2.4], look_at: [0.0, -0.15, 0.9], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_ne, position: [1.4, 1.2, 2.4], look_at: [0.0, -0.15, 0.9], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_top, position: [0.0, -0.6, 2.55], look_at: [0.0, -0.15, 0.8], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}

objects:
  - {id: box_1, type: box, size: [1.06, 0.14, 0.10], pose: {xyz: [-0.55, -0.28, 0.85], rpy: [0, 0, 0]}, area: 1}
  - {id: box_2, type: box, size: [1.06, 0.14, 0.10], pose: {xyz: [0.55, -0.28, 0.85], rpy: [0, 0, 0]}, area: 2}
  - {id: juice_1, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [-0.115, -0.06, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_2, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [-0.040, -0.06, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_3, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [-0.115, 0.00, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_4, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [-0.040, 0.00, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_5, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [0.115, -0.06, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_6, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [0.040, -0.06, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_7, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [0.115, 0.00, 0.8625], rpy: [0, 0, 0]}}
  - {id: juice_8, type: box, size: [0.063, 0.04, 0.105], pose: {xyz: [0.040, 0.00, 0.8625], rpy: [0, 0, 0]}}

tasks:   # Table 4.4/4.5: T1-T4 first box, T5-T8 second box (T5-T8 need T1-T4 first). The robot's task i moves juice_i.
  # Every task: w_R 0.6, t_R 10 s, w_H 0.1, t_H 15 s. Goals [rad]: pre-grasp, grasp, pre-place, place.
  # The area and human_location are where the operator works when the task is his: the operator's end of the box.
  - task: 1
    robot: arm
    area: 1
    goals:
      - [-0.663, -1.991, 2.327, -1.907, -1.571, 0.000]
      - [-0.663, -1.700, 2.570, -2.441, -1.571, 0.000]
      - [-0.423, -1.523, 1.959, -2.006, -1.571, 0.000]
      - [-0.423, -1.306, 2.133, -2.398, -1.571, 0.000]
    human_location: [-1.025, -0.80, 0.0]
  - task: 2
    robot: arm
    area: 1
    goals:
      - [-0.508, -2.022, 2.343, -1.892, -1.571, 0.000]
      - [-0.508, -1.729, 2.592, -2.434, -1.571, 0.000]
      - [-0.317, -1.537, 1.973, -2.007, -1.571, 0.000]
      - [-0.317, -1.317, 2.149, -2.402, -1.571, 0.000]
    human_location: [-1.025, -0.80, 0.0]
  - task: 3
    robot: arm
    area: 1
    goals:
      - [-0.768, -2.131, 2.393, -1.833, -1.571, 0.000]
      - [-0.768, -1.837, 2.663, -2.397, -1.571, 0.000]
      - [-0.463, -1.623, 2.058, -2.006, -1.571, 0.000]
      - [-0.463, -1.388, 2.244, -2.427, -1.571, 0.000]
    human_location: [-1.025, -0.80, 0.0]
  - task: 4
    robot: arm
    area: 1
    goals:
      - [-0.595, -2.172, 2.409, -1.808, -1.571, 0.000]
      - [-0.595, -1.880, 2.687, -2.378, -1.571, 0.000]
      - [-0.349, -1.639, 2.074, -2.005, -1.571, 0.000]
      - [-0.349, -1.401, 2.261, -2.431, -1.571, 0.000]
    human_location: [-1.025, -0.80, 0.0]
  - task: 5
    robot: arm
    area: 2
    goals:
      - [-0.141, -1.991, 2.327, -1.907, -1.571, 0.000]
      - [-0.141, -1.700, 2.570, -2.441, -1.571, 0.000]
      - [-0.088, -1.523, 1.959, -2.006, -1.571, 0.000]
      - [-0.088, -1.306, 2.133, -2.398, -1.571, 0.000]
    human_location: [1.025, -0.80, 0.0]
  - task: 6
    robot: arm
    area: 2
    goals:
      - [-0.322, -2.022, 2.343, -1.892, -1.571, 0.000]
      - [-0.322, -1.729, 2.592, -2.434, -1.571, 0.000]
      - [-0.200, -1.537, 1.973, -2.007, -1.571, 0.000]
      - [-0.200, -1.317, 2.149, -2.402, -1.571, 0.000]
    human_location: [1.025, -0.80, 0.0]
  - task: 7
    robot: arm
    area: 2
    goals:
      - [-0.165, -2.131, 2.393, -1.833, -1.571, 0.000]
      - [-0.165, -1.837, 2.663, -2.397, -1.571, 0.000]
      - [-0.096, -1.623, 2.058, -2.006, -1.571, 0.000]
      - [-0.096, -1.388, 2.244, -2.427, -1.571, 0.000]
    human_location: [1.025, -0.80, 0.0]
  - task: 8
    robot: arm
    area: 2
    goals:
      - [-0.379, -2.172, 2.409, -1.808, -1.571, 0.000]
      - [-0.379, -1.880, 2.687, -2.378, -1.571, 0.000]
      - [-0.220, -1.639, 2.074, -2.005, -1.571, 0.000]
      - [-0.220, -1.401, 2.261, -2.431, -1.571, 0.000]
    human_location: [1.025, -0.80, 0.0]
