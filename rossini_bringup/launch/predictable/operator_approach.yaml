# The operator of the section 6.1.4 experiments (launch/predictable.launch; schema: src/rossini_sim/README.md).
# ASSUMED (the thesis gives only "at 4.5 <= t <= 9.5 s the human operator approaches the robot" of a 12.66 s
# motion): he walks from the human area to the edge of the path ahead of the robot (the goal is sent at sim time
# 2 s; the base takes 5.6 s from q_i to q_f unhindered), stands there 4 s and walks back. At 0.3 m from the base's
# path the robot cannot follow it past him without moving toward him: the confident robot (large cubes) leaves its
# path and goes round him, the unconfident one (small cubes) waits until he leaves. (Standing 0.45 m off the path,
# in the first version of this script, both passed him at full speed with no speed toward him, and their times
# differed only by how much each lagged q_des: 0.2-1.5 s from run to run.)
start: {position: [2.6, -2.2], yaw: 1.57}
seed: 1
variation: 0.0
segments:
  - {type: stand, duration: 1.5}
  - {type: walk_to, point: [2.6, -0.3], speed: 0.8}
  - {type: stand, duration: 4.0}
  - {type: walk_to, point: [2.6, -2.2], speed: 0.8}
  - {type: stand, duration: 120.0}
