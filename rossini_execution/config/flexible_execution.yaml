# Parameters of the execution nodelet for the section 3.5 experiment (rossini_bringup/launch/flexible_execution.launch),
# loaded over config/execution.yaml. README.md "Section 3.5 experiment" explains each work-around.
use_separation: false   # RS4 is not run in this experiment (see the launch file): delta_s = 1, no RS4 stop
# The ISO/TS 15066 values are the PRBT's own stopping performance, in rossini_description/cells/prbt_bench.yaml
# (a = 1.54 m/s^2 at the flange, T_r = 50 ms). Table 4.3 is the UR10e's (a = 3.71 m/s^2, T_r = 2 ms): with it the
# rows of (3.16) bind only inside the protective distance, and the approach run shows no scaling.
# As in section 3.5, the horizon check (Alg. 4) replans when the path would collide with the human; that the
# robot merely comes too close is left to the scaling and to beta (eq. 3.21). New plans still keep
# human_clearance (0.21 m) from him, out of the protective distance. With horizon_clearance = human_clearance
# (the default) any path entering the protective distance is replanned at once, and beta, or waiting without
# it, is hardly ever seen.
horizon_clearance: 0.05
# (3.16) limits only the velocity toward the human: a robot that came inside the protective distance may move
# away, so that a beta replan can take it out (Fig. 3.5e). Without beta its path leads on toward the human,
# and it stays where it is until he leaves (Fig. 3.5f).
retreat_in_protective_stop: true
# The rows of (3.16) bring the robot to rest 5 mm outside the protective distance: its one-cycle lag carries it
# 1-3 mm further, and inside, only a path leading straight away would let it move. Outside, a beta replan
# that keeps the human as far as he is (MotionSupervisor's fallback) can start.
speed_limit_margin: 0.005
# Work-around: with the PRBT's position interface the simulated robot stops on every 20 Hz position set-point
# (q + q_dot_cmd T_r, eq. 3.20), so it reaches only ~1/3 of the commanded speed; the acceleration rows of (3.16),
# which use the measured q_dot, then hold alpha at ~0.21 on the whole path (binding "acceleration:0") and beta
# fires with nobody near. Velocity commands at the same 20 Hz do not.
control_interface: velocity
# The default 20 1/s (K T_r = 1 at 20 Hz) overshoots with the one-cycle lag of the robot: alpha = 0 ("acceleration
# relaxed; alpha >= 0") after merges and at the end of a trajectory, which fires beta and cascades replans.
tracking_gain: 5.0
# The protective stop's operator as in the thesis: his measured speed holds while the robot stops (eq. 3.14's
# model). With the default, 20 m/s^2 (a hand that starts to move), the slow-braking PRBT (3.49 rad/s^2, 50 ms)
# was held 41.7 s of a 48.5 s approach run (1 task done, 4 stopped): the experiment shows no scaling. This
# reproduces section 3.5; it is not safe against a hand that shoots out (issue 22).
human_max_acceleration: 0.0
