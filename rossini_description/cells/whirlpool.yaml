# whirlpool: Whirlpool washing-machine line. A Fanuc CR-35iA picks a counterweight and inserts it into the
# machine on the conveyor, holds it while the operator screws it in, then releases it.
# Source: thesis §4.3.3 (Tables 4.6 and 4.7, Fig. 4.10-4.13). The workspace is split into three zones:
# red (robot only), blue (collaborative) and cyan (human only). The robot is position controlled at
# T_r = 100 ms and carries a VINTIV gripper with a 2D camera and a PILZ safety skin. Tasks are allocated a
# priori and never rescheduled.
# Fig. 4.11b is not in the text, so the layout and every dimension are ASSUMED:
#   - the conveyor runs along world x, 6.0 x 0.8 m, belt top at z = 0.50 m. The machine is stopped at the
#     insertion station x = 0 (cabinet 0.6 x 0.6 x 0.85 m, open at the top, so its top is at 1.35 m).
#   - the robot stands on the floor on the +y side at (0, 1.35, 0), yawed -pi/2 (base_link +x faces the line).
#     Kinematics from urdf/cr35ia.urdf: J2 axis at 1.18 m, J1 = 0 faces the line.
#   - the counterweight container (0.8 x 0.6 x 0.45 m) sits in the red zone to the robot's +x side (J1 ~ +pi/2).
#     Counterweights are 0.40 x 0.15 x 0.12 m concrete blocks.
#   - gripper TCP 0.35 m beyond tool0, on the top face of the counterweight. Every goal has the tool pointing down.
#   - the counterweight goes into the machine 0.1 m off its centre, on the operator side (TCP (0, -0.1, 1.21)).
#     The operator works across the conveyor (-y side), in the cyan zone, and reaches into the machine in the blue zone.
#   - four depth cameras within about 3 m of the arm (the thesis gives no number; see cameras: below).
cell:
  name: whirlpool
  description: "Whirlpool use case (thesis 4.3.3): Fanuc CR-35iA inserts a counterweight into a washing machine on the line; the operator screws it while the robot holds it. Red = robot only, blue = collaborative, cyan = human only."
  frame: world
  bounds: {min: [-3.2, -2.2, 0.0], max: [3.2, 2.6, 3.2]}   # [m] (assumed)

safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3's a_max, C, Z_d, Z_r (the thesis gives no values for the CR-35iA) with T_r = 100 ms: the arm is
#   position controlled and reacts to a new limit with its next set-point (section 4.3.3).
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.1                # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: cr35ia
    base_pose: {xyz: [0.0, 1.35, 0.0], rpy: [0.0, 0.0, -1.5708]}   # [m],[rad] (assumed)
    home: [1.571, 0.226, 0.053, 0.000, -1.398, 0.000]   # [rad] home = over the counterweight container, TCP at (1.2, 1.35, 1.5)

static_geometry:
  - {id: conveyor, type: box, size: [6.0, 0.8, 0.50], pose: {xyz: [0.0, 0.0, 0.25], rpy: [0, 0, 0]}}
  # the washing machine standing at the insertion station (the line is not simulated: see README "Whirlpool"):
  # its body up to z = 1.0 m (drum), then the four walls of the open cabinet up to 1.35 m
  - {id: machine_body, type: box, size: [0.6, 0.6, 0.50], pose: {xyz: [0.0, 0.0, 0.75], rpy: [0, 0, 0]}}
  - {id: machine_wall_operator, type: box, size: [0.6, 0.02, 0.35], pose: {xyz: [0.0, -0.29, 1.175], rpy: [0, 0, 0]}}
  - {id: machine_wall_robot, type: box, size: [0.6, 0.02, 0.35], pose: {xyz: [0.0, 0.29, 1.175], rpy: [0, 0, 0]}}
  - {id: machine_wall_upstream, type: box, size: [0.02, 0.56, 0.35], pose: {xyz: [-0.29, 0.0, 1.175], rpy: [0, 0, 0]}}
  - {id: machine_wall_downstream, type: box, size: [0.02, 0.56, 0.35], pose: {xyz: [0.29, 0.0, 1.175], rpy: [0, 0, 0]}}
  - {id: counterweight_container, type: box, size: [0.8, 0.6, 0.45], pose: {xyz: [1.2, 1.35, 0.225], rpy: [0, 0, 0]}}

areas:   # the three zones of Fig. 4.11b (extents assumed)
  - {id: 1, name: "red", access: robot_only, min: [-1.0, 0.65, 0.0], max: [2.0, 2.4, 3.0]}    # robot and counterweight container
  - {id: 2, name: "blue", access: shared, min: [-1.0, -0.55, 0.0], max: [1.0, 0.65, 3.0]}     # conveyor section at the insertion station
  - {id: 3, name: "cyan", access: human_only, min: [-1.6, -2.0, 0.0], max: [1.6, -0.55, 3.0]} # operator side of the line

cameras:   # ASSUMED placement. Depth noise grows with the square of the range (rossini_sim depth_camera.yaml: 4.2 cm at
           # 4 m), and RS4 pads the robot's capsules by 8 cm: at the corners of the cell (4-5 m from the arm) the arm's
           # own noisy points fell outside its padded capsules and RS4 took them for a human touching it. So the
           # cameras are within about 3 m of the arm: two above the robot's side, one above the station looking down
           # (it sees the operator, the machine and the arm over it), and one on the operator's side.
  - {name: cam_ne, position: [1.8, 2.5, 2.8], look_at: [0.6, 0.6, 1.0], width: 320, height: 240, horizontal_fov: 1.3, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_nw, position: [-1.0, 2.5, 2.8], look_at: [0.3, 0.5, 1.0], width: 320, height: 240, horizontal_fov: 1.3, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_top, position: [0.0, -0.4, 2.9], look_at: [0.0, -0.5, 0.8], width: 320, height: 240, horizontal_fov: 1.5, rate: 24.0, min_range: 0.3, max_range: 6.0}
  - {name: cam_s, position: [0.0, -2.1, 2.6], look_at: [0.0, -0.2, 1.0], width: 320, height: 240, horizontal_fov: 1.3, rate: 24.0, min_range: 0.3, max_range: 6.0}

objects:
  - {id: washing_machine, type: box, size: [0.6, 0.6, 0.85], pose: {xyz: [0.0, 0.0, 0.925], rpy: [0, 0, 0]}, area: 2}   # at the insertion station; it moves along +x on the line
  - {id: counterweight_1, type: box, size: [0.40, 0.15, 0.12], pose: {xyz: [1.2, 1.20, 0.51], rpy: [0, 0, 0]}, area: 1}
  - {id: counterweight_2, type: box, size: [0.40, 0.15, 0.12], pose: {xyz: [1.2, 1.38, 0.51], rpy: [0, 0, 0]}, area: 1}
  - {id: counterweight_3, type: box, size: [0.40, 0.15, 0.12], pose: {xyz: [1.2, 1.56, 0.51], rpy: [0, 0, 0]}, area: 1}

tasks:   # Table 4.6/4.7. S_H = {T5}, S_R = {T1, T2, T3, T4, T6}. Robot tasks cost w_H = 999, so the human
         # never does them. Their human_location is the operator's station in the cyan zone.
  - task: 1   # wait for a new washing machine at the home pose over the container (§4.3.3: "if it is not in the home
              # position, it goes over the counterweight container")
    robot: arm
    area: 1
    goals:
      - [1.571, 0.226, 0.053, 0.000, -1.398, 0.000]
    human_location: [0.0, -0.9, 0.0]
  - task: 2   # pick the counterweight: 2D camera view, pre-grasp, grasp counterweight_1, lift
    robot: arm
    area: 1
    goals:
      - [1.571, 0.234, 0.178, 0.000, -1.515, 0.000]
      - [1.446, 0.547, -0.359, 0.000, -0.664, 0.000]
      - [1.446, 0.789, -0.346, 0.000, -0.435, 0.000]
      - [1.446, 0.314, -0.224, 0.000, -1.033, 0.000]
    human_location: [0.0, -0.9, 0.0]
  - task: 3   # track the washing machine: leave the red zone, then hold a camera pose over the machine
    robot: arm
    area: 2
    goals:
      - [0.507, 0.032, 0.068, 0.000, -1.606, 0.000]
      - [0.000, 0.648, 0.813, 0.000, -1.737, 0.000]
    human_location: [0.0, -0.9, 0.0]
  - task: 4   # insert the counterweight: align 0.25 m above the cabinet top, then insert (counterweight bottom at z ~1.09, inside the cabinet)
    robot: arm
    area: 2
    goals:
      - [0.000, 0.616, 0.705, 0.000, -1.659, 0.000]
      - [0.000, 0.597, 0.225, 0.000, -1.198, 0.000]
    human_location: [0.0, -0.9, 0.0]
  - task: 5   # screw the counterweight. Human only (w_R = 999); the robot keeps holding at the T4 pose.
    robot: arm
    area: 2
    robot_capable: false
    goals: []
    human_location: [0.0, -0.62, 0.0]   # right at the cyan/blue border, 0.5 m from the screw point
  - task: 6   # release the counterweight (the operator presses the button on the gripper), retreat above the machine,
              # back out to the blue/red border. Going home is the start of the next T1.
    robot: arm
    area: 2
    goals:
      - [0.000, 0.616, 0.705, 0.000, -1.659, 0.000]
      - [0.507, 0.032, 0.068, 0.000, -1.606, 0.000]
    human_location: [0.0, -0.9, 0.0]
