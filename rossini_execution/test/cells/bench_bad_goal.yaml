# Test cell for execution_inputs.test: the lab's UR10e-class arm on a bench, with a task whose goal puts the
# upper arm into the bench top (shoulder_lift = +0.8 rad points it below the mounting plane), one free task
# and one task the robot cannot do. Area 2 holds the free goal's tool but not home's (avoid_areas).
cell:
  name: bench_bad_goal
  description: "execution_inputs.test: goals in collision, unknown and robot-incapable tasks"
  frame: world
  bounds: {min: [-1.6, -1.6, 0.0], max: [1.6, 1.6, 2.6]}
safety:   # ISO/TS 15066 speed and separation monitoring (eq. 3.4), read by RS4, execution, planners and checks.
#   Source: Table 4.3.
  max_deceleration: 3.71            # [m/s^2] a_max, absolute value
  reaction_time: 0.002              # [s] T_r
  intrusion_distance: 0.21          # [m] C
  human_position_uncertainty: 0.0   # [m] Z_d
  robot_position_uncertainty: 0.01  # [m] Z_r

robots:
  - name: arm
    model: ur10e
    base_pose: {xyz: [0.0, 0.40, 0.90], rpy: [0.0, 0.0, 1.5708]}
    home: [-0.397, -2.034, 1.933, -1.470, -1.571, 0.000]
static_geometry:
  - {id: bench_top, type: box, size: [2.0, 1.0, 0.05], pose: {xyz: [0.0, 0.0, 0.875], rpy: [0, 0, 0]}}
areas:
  - {id: 1, name: "bench", access: shared, min: [-0.8, -0.45, 0.9], max: [0.8, 0.45, 1.5]}
  - {id: 2, name: "around the free goal's tool (0.32, 0.09, 1.45), away from home's (0, -0.05, 1.45)", access: shared, min: [0.22, -0.05, 1.30], max: [0.45, 0.25, 1.70]}
cameras: []
objects: []
tasks:
  - task: free
    robot: arm
    area: 1
    goals:
      - [0.397, -2.034, 1.933, -1.470, -1.571, 0.000]
    human_location: [0.0, -0.85, 0.0]
  - task: into_bench
    robot: arm
    area: 1
    goals:
      - [0.0, 0.8, 0.0, 0.0, 0.0, 0.0]
    human_location: [0.0, -0.85, 0.0]
  - task: human_only
    robot: arm
    area: 1
    robot_capable: false
    goals: []
    human_location: [0.0, -0.85, 0.0]
