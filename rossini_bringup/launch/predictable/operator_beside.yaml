# The operator of the Table 6.1 runs of the section 6.1.4 experiments (launch/predictable.launch with obstacles:=false;
# schema: src/rossini_sim/README.md). ASSUMED, as operator_approach.yaml: he walks from the human area to 0.45 m
# beside the path ahead of the robot, stands there 4 s and walks back. There chapter 3's scaling holds its robot
# (alpha below alpha_min: speed toward him) and its beta replans take it round him, as in the thesis' comparison,
# while the proposed planner passes him within its cubes. (With operator_approach.yaml's 0.3 m, chapter 3's robot
# waited without replanning: 11.7 s, 2.91 m of end effector path, against the proposed planner's 8.7 s and 3.13-3.18 m,
# its way round him; session 26.)
start: {position: [2.6, -2.2], yaw: 1.57}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.5}
  - {type: walk_to, point: [2.6, -0.45], speed: 0.8}
  - {type: stand, duration: 4.0}
  - {type: walk_to, point: [2.6, -2.2], speed: 0.8}
  - {type: stand, duration: 120.0}
