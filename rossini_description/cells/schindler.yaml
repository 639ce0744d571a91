# schindler: Schindler elevator-panel station. The robot assembles the push-button (bottom) part of the panel
# and the operator places the display and does the wiring.
# Source: thesis §4.3.3 "Schindler Use Case" (Tables 4.8 and 4.9, Fig. 4.14-4.17).
# Robot: the thesis uses a new 6-axis SUPSI arm (payload 13.5 kg, reach 1.0 m, no velocity interface,
# position controlled at T_r = 20 ms) with a Robotiq 2-finger gripper and a 2D camera. It is modelled here with
# the ur10e model, not the prbt, because:
#   - the UR10e (12.5 kg, 1.3 m) is much closer to 13.5 kg / 1.0 m than the PRBT (6 kg, 0.74 m);
#   - with the PRBT's 0.74 m reach, the panel and the button station could not both sit within reach of one base.
# To respect the real 1.0 m reach, every goal keeps the flange within 1.0 m of the shoulder (checked).
# Fig. 4.14b/4.15 are not in the text, so the layout and sizes are ASSUMED:
#   - table 1.8 x 1.0 m with its top at z = 0.85 m. World origin = table centre at floor level, +y = robot
#     side, -y = operator side (operator at y = -0.85).
#   - robot on the back edge at (0, 0.35, 0.85), yawed +pi/2. rossini's ur10e base_link is the UR DH base frame,
#     so shoulder_pan = 0 points the arm along base_link -x = world -y, toward the operator.
#   - the panel board (0.9 x 0.25 m) lies flat in the middle, with its barcode near its +x end. On the robot's right
#     (+x) is the button preparation station: 3D-printed button container, mirror, button casing and frame feeder.
#     On the operator's left (-x) is the display storage, where he also fits the display and does the wiring
#     (T7, T8: area 3). Why there and not at the panel's centre: the ISO/TS 15066 rows of the RS4 channel allow no
#     speed toward the operator within about 0.53 m of his voxels (C + Z_r = 0.22 m, v_h = 2 m/s over T_r = 20 ms +
#     RS4's frame period and age, about 0.11 s, and RS4's 0.087 m quantisation margin, eq. 3.14). With his hands at
#     the panel's centre the robot, scanning the barcode in T2 in front of him, was held at alpha = 0 for as long as
#     he stood there (every try of T2 ended "alpha is held at 0 by iso:rs4:<link>").
#   - gripper TCP 0.15 m beyond tool0. Goals have the tool pointing down. The screwing in T6 is modelled as
#     approach / screw poses at two screw positions on the frame.
#   - the thesis has no zoning for Schindler, so all areas are shared (rescheduling is disabled anyway).
cell:
  name: schindler
  description: "Schindler use case (thesis 4.3.3): the robot (SUPSI arm, ur10e model) scans the panel, orders the buttons, fits them to frames, places and screws the frames; the operator places the panel and the display and wires it."
  frame: world
  bounds: {min: [-1.6, -1.6, 0.0], max: [1.6, 1.4, 2.6]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3's a_max, C, Z_d, Z_r (the thesis gives no values for the SUPSI arm) with T_r = 20 ms: the arm is
#   position controlled and reacts to a new limit with its next set-point (section 4.3.3).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.02               # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: ur10e
    base_pose: {xyz: [0.0, 0.35, 0.85], rpy: [0.0, 0.0, 1.5708]}   # [m],[rad] (assumed)
    home: [0.426, -1.951, 2.009, -1.629, -1.571, 0.000]   # [rad] TCP at (0.35, 0.0, 1.30), pointing down

static_geometry:
  - {id: table_top, type: box, size: [1.8, 1.0, 0.05], pose: {xyz: [0.0, 0.0, 0.825], rpy: [0, 0, 0]}}   # top at z = 0.85 (assumed)
  - {id: table_leg_1, type: cylinder, radius: 0.03, length: 0.80, pose: {xyz: [0.85, 0.45, 0.40], rpy: [0, 0, 0]}}
  - {id: table_leg_2, type: cylinder, radius: 0.03, length: 0.80, pose: {xyz: [-0.85, 0.45, 0.40], rpy: [0, 0, 0]}}
  - {id: table_leg_3, type: cylinder, radius: 0.03, length: 0.80, pose: {xyz: [0.85, -0.45, 0.40], rpy: [0, 0, 0]}}
  - {id: table_leg_4, type: cylinder, radius: 0.03, length: 0.80, pose: {xyz: [-0.85, -0.45, 0.40], rpy: [0, 0, 0]}}

areas:   # (assumed) farthest bottom corner from the robot base (0, 0.35): area 1 0.94 m, area 2 1.00 m
  - {id: 1, name: "panel assembly", access: shared, min: [-0.50, -0.45, 0.85], max: [0.50, 0.05, 1.35]}
  - {id: 2, name: "button preparation", access: shared, min: [0.55, -0.17, 0.85], max: [0.86, 0.45, 1.35]}
  - {id: 3, name: "display storage", access: shared, min: [-0.95, -0.45, 0.85], max: [-0.55, 0.05, 1.35]}

cameras:   # ASSUMED placement, as in datalogic.yaml: two on the robot's side and one above the table, so that the
           # operator's shadows (occluded voxels, counted as possibly human by RS4) fall away from the robot
  - {name: cam_nw, position: [-1.5, 1.3, 2.5], look_at: [0.1, -0.1, 0.9], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_ne, position: [1.5, 1.3, 2.5], look_at: [0.1, -0.1, 0.9], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_top, position: [0.0, -0.6, 2.55], look_at: [0.0, -0.15, 0.85], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}

objects:   # sizes assumed
  - {id: panel_board, type: box, size: [0.90, 0.25, 0.03], pose: {xyz: [0.0, -0.20, 0.865], rpy: [0, 0, 0]}, area: 1}   # shown after T1 (placed by the operator)
  - {id: barcode_label, type: box, size: [0.06, 0.03, 0.002], pose: {xyz: [0.38, -0.20, 0.881], rpy: [0, 0, 0]}, area: 1}
  - {id: button_container, type: box, size: [0.12, 0.12, 0.06], pose: {xyz: [0.62, 0.33, 0.88], rpy: [0, 0, 0]}, area: 2}   # buttons inside, order unknown
  - {id: mirror, type: box, size: [0.10, 0.10, 0.01], pose: {xyz: [0.62, 0.12, 0.855], rpy: [0, 0, 0]}, area: 2}
  - {id: button_casing, type: box, size: [0.12, 0.20, 0.03], pose: {xyz: [0.72, -0.05, 0.865], rpy: [0, 0, 0]}, area: 2}
  - {id: frame_feeder, type: box, size: [0.12, 0.12, 0.05], pose: {xyz: [0.78, 0.33, 0.875], rpy: [0, 0, 0]}, area: 2}
  - {id: display, type: box, size: [0.25, 0.15, 0.03], pose: {xyz: [-0.72, -0.15, 0.865], rpy: [0, 0, 0]}, area: 3}

tasks:   # Table 4.8/4.9. S_H = {T1, T7, T8}, S_R = {T2..T6}. Robot tasks cost w_H = 999 (Schindler wants the
         # buttons automated), but the operator could do them; their human_location is in front of the area.
  - task: 1   # pick and place of the panel board (human only, w_R = 999)
    robot: arm
    area: 1
    robot_capable: false
    goals: []
    human_location: [0.0, -0.85, 0.0]
  - task: 2   # scan of the barcode: camera pose 0.3 m above the label
    robot: arm
    area: 1
    goals:
      - [0.341, -1.589, 1.940, -1.922, -1.571, 0.000]
    human_location: [0.30, -0.85, 0.0]
  - task: 3   # order the buttons: above container, pick, show to the 2D camera over the mirror, above casing, place
    robot: arm
    area: 2
    goals:
      - [1.254, -1.611, 2.116, -2.075, -1.571, 0.000]
      - [1.254, -1.326, 2.288, -2.532, -1.571, 0.000]
      - [0.949, -1.470, 2.116, -2.216, -1.571, 0.000]
      - [0.851, -1.246, 1.788, -2.113, -1.571, 0.000]
      - [0.851, -1.089, 1.882, -2.363, -1.571, 0.000]
    human_location: [0.70, -0.85, 0.0]
  - task: 4   # fix the buttons to the frames: pick a frame from the feeder, press it onto the buttons in the casing
    robot: arm
    area: 2
    goals:
      - [1.320, -1.352, 1.829, -2.048, -1.571, 0.000]
      - [1.320, -1.168, 1.962, -2.365, -1.571, 0.000]
      - [0.851, -1.246, 1.788, -2.113, -1.571, 0.000]
      - [0.851, -1.101, 1.877, -2.347, -1.571, 0.000]
    human_location: [0.70, -0.85, 0.0]
  - task: 5   # pick and place of the frames in the panel: casing (area 2) -> panel (area 1)
    robot: arm
    area: 1
    goals:
      - [0.851, -1.246, 1.788, -2.113, -1.571, 0.000]
      - [0.851, -1.101, 1.877, -2.347, -1.571, 0.000]
      - [-0.044, -1.702, 2.197, -2.066, -1.571, 0.000]
      - [-0.044, -1.432, 2.370, -2.509, -1.571, 0.000]
    human_location: [0.15, -0.85, 0.0]
  - task: 6   # screw the frames: approach / screw at two screw positions, then retreat
    robot: arm
    area: 1
    goals:
      - [-0.174, -1.674, 2.276, -2.173, -1.571, 0.000]
      - [-0.174, -1.453, 2.396, -2.514, -1.571, 0.000]
      - [0.082, -1.608, 2.216, -2.179, -1.571, 0.000]
      - [0.082, -1.400, 2.329, -2.500, -1.571, 0.000]
      - [-0.044, -1.744, 2.135, -1.962, -1.571, 0.000]
    human_location: [0.15, -0.85, 0.0]
  - task: 7   # pick and place of the display: from the display storage onto the panel's top end (human only)
    robot: arm
    area: 3
    robot_capable: false
    goals: []
    human_location: [-0.75, -0.85, 0.0]
  - task: 8   # wiring of the electronic parts, at the display end (human only)
    robot: arm
    area: 3
    robot_capable: false
    goals: []
    human_location: [-0.75, -0.85, 0.0]
