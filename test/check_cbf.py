#!/usr/bin/python3
"""rostest checker of the collaborative transport of thesis section 6.2.5 (test/cbf.test): runs rossini_bringup/launch/cbf.launch
once (no snapshots) in a roslaunch of its own on a loopback port, and asserts on the driver's summary.json
(rossini_mobile/scripts/cbf_transport.py):
  - the run ended with the driver's exit, no process died; the controller ran before it was first switched on
    (sim_clock waits for it; a slow start-up would leave it less of the run, not fewer of the steps it was up for), it
    ran a cycle for at least 90 % of the simulator's 500 Hz steps from its first cycle to its last (an idle
    machine: 99.7 %), no two cycles were as far apart as the robot's command watchdog (25 steps: the robot would
    have braked itself; 8 ms at most seen), and 90 % of the cycles were matched to the measured joint state of
    the same stamp;
  - no cycle with the controller on failed or braked for bad input (stale shells, a failed QP, ...);
  - follow (6.22): while the controller is on and the end effector has been inside the sphere since it was
    switched on (0.5 s after), |x_ee - centre| <= R(t) + FOLLOW_MARGIN (the soft follow row's slack: 0.049 m in
    session 15); every return inside after a switch-on took less than MAX_RETURN_S; the end effector was more than
    the driver's band margin (0.08 m) outside the sphere for 0.1 s or more only in intervals that started while the
    controller was off, at least in two of the off phases (the thesis: the initial phase and while the operator
    picks the load);
  - safety (6.24): min over the cycles with the controller on of (link capsule distance to the operator's shells
    - d_safe) >= -SAFETY_MARGIN;
  - the base never moved sideways: the measured speed across its heading <= LATERAL_MARGIN;
  - the weights W, from 1 s after each mode started (the robot first brakes from the last phase): in the phases
    with w_m >> w_b the base travelled at least MIN_BASE_TRAVEL and the fastest arm joint at most MAX_ARM_TRAVEL
    (integral of its |speed|); in those with w_b >> w_m the base stayed below MAX_BASE_SPEED (MAX_BASE_TRAVEL in
    all) while the fastest arm joint travelled at least MIN_ARM_TRAVEL. Session 15: base 4.34 m and arm 0.076 rad,
    then base 0.008 m (at most 0.006 m/s) and arm 0.67 rad; min safety h 0.059 m (0.009-0.063 m in the runs while
    the script was tuned; -0.03 m when the guided gripper ended 0.48 m from his body and his turn into the carry
    swung his shells into it: the robot at rest cannot back away faster than its acceleration limits);
  - the pick reached the load and the place put it on its stand: where the end effector was when the load was taken
    (the script's `load: carried`) is within GRIP_TOLERANCE of the grip point on the cell's load (summary.json
    gripper_at_pick), and where it was when the load was placed (`load: placed`) within GRIP_TOLERANCE of the same
    point on the load lying on the cell's place target (gripper_at_place). Session 29: pick 0.115 and 0.116 m in two
    runs, 0.58 m short before the approach was changed; the place 0.92 m short. Session 30 (the stand where his walk
    leaves the load, see cells/mobile_cbf.yaml): pick 0.080-0.086 m and place 0.047-0.065 m in three runs.

Parameters (private): ~launch, ~runner (rossini_bringup/scripts/launch_runner.py), ~out, ~real_time_factor, ~duration (sim s),
~timeout (wall s), ~port.
"""
import json
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import run_launch  # noqa: E402

CONTROL_RATE = 500.0    # [Hz] the model's (robots/mir100_ur10e.yaml)
WATCHDOG_S = 25 / CONTROL_RATE  # [s] robot_sim's ~watchdog_cycles: without a command for as long, it brakes
FOLLOW_MARGIN = 0.08    # [m] beyond R(t) while the controller is on: the soft follow row's slack (beta = 1)
MAX_RETURN_S = 3.0      # [s] from switch-on with the operator out of reach until the end effector is inside
SAFETY_MARGIN = 0.005   # [m] below d_safe: the safety rows' 1e-3 m/s of room over the run
# [m/s] (6.26): no sideways speed. The simulator's joint velocities of base_x, base_y use one heading per 2 ms step
# while the heading turns within it: up to v omega dt = 1.5 m/s * 1.5 rad/s * 0.002 s (measured 7e-4).
LATERAL_MARGIN = 0.005
MIN_BASE_TRAVEL = 3.0   # [m] in the base-only phases: the base did follow him
MAX_ARM_TRAVEL = 0.25   # [rad] the fastest arm joint in the base-only phases
MAX_BASE_SPEED = 0.02   # [m/s] in the arm-only phases
MAX_BASE_TRAVEL = 0.05  # [m] in the arm-only phases
MIN_ARM_TRAVEL = 0.3    # [rad] the fastest arm joint in the arm-only phases: the operator did guide it
# [m] gripper to the load's grip point when the load is taken or placed: the last R of the guide (0.05 m) plus his
# open-loop lead (the scripted hand does not see the gripper)
GRIP_TOLERANCE = 0.15


class CbfTransport(unittest.TestCase):
    def test_transport(self):
        out = rospy.get_param("~out")
        rtf = float(rospy.get_param("~real_time_factor", 1.0))
        duration = float(rospy.get_param("~duration", 46.0))
        args = ["out:=" + out, "real_time_factor:=%s" % rtf, "duration:=%s" % duration, "snapshots:=false"]
        ended, died = run_launch(rospy.get_param("~runner"), rospy.get_param("~launch"), out,
                                 int(rospy.get_param("~port", 11470)), float(rospy.get_param("~timeout", 240.0)),
                                 "cbf_transport", args, outputs=("summary.json",))
        path = os.path.join(out, "summary.json")
        self.assertTrue(os.path.exists(path), "no summary.json (run ended: %s); see %s/launch.log" % (ended, out))
        self.assertEqual(died, [], "processes died; see %s/launch.log" % out)
        with open(path) as f:
            s = json.load(f)
        rospy.loginfo("check_cbf: cycles %.3f-%.3f s, max gap %.3f s", s["first_cycle_s"], s["last_cycle_s"],
                      s["max_cycle_gap_s"])
        rospy.loginfo("check_cbf: %d cycles (%d on, %d active), follow excess %.4f m, returns %s, out of band %s, "
                      "min safety h %.4f m (max safety slack %.2e, %d safety QPs), lateral %.2e m/s, base-only: arm "
                      "%.4f rad/s base %.3f m/s, travel base %.2f m arm %.3f rad; arm-only: base %.4f m/s arm %.3f "
                      "rad/s, travel base %.4f m arm %.3f rad; solve median %.0f p99 %.0f max %.0f us", s["cycles"], s["enabled_cycles"], s["active_cycles"], s["follow_max_excess_m"],
                      s["returns_inside"], s["out_of_band"], s["min_safety_h_m"], s["max_safety_slack"],
                      s["safety_stage_cycles"], s["max_lateral_speed_m_s"], s["max_arm_speed_base_only_rad_s"],
                      s["max_base_speed_base_only_m_s"], s["base_travel_base_only_m"], s["arm_travel_base_only_rad"],
                      s["max_base_speed_arm_only_m_s"], s["max_arm_speed_arm_only_rad_s"], s["base_travel_arm_only_m"],
                      s["arm_travel_arm_only_rad"], s["solve_time_median_us"], s["solve_time_p99_us"],
                      s["solve_time_max_us"])

        first_on = min(p["start"] for p in s["phases"] if p["enabled"])
        self.assertLess(s["first_cycle_s"], first_on, "the controller's first cycle came after its switch-on")
        steps = round((s["last_cycle_s"] - s["first_cycle_s"]) * CONTROL_RATE) + 1
        self.assertGreaterEqual(s["cycles"], 0.9 * steps, "control cycles missed: %d of the %d steps from %.3f to "
                                "%.3f s" % (s["cycles"], steps, s["first_cycle_s"], s["last_cycle_s"]))
        self.assertLess(s["max_cycle_gap_s"], WATCHDOG_S, "cycles %.3f s apart: the robot's watchdog braked it"
                        % s["max_cycle_gap_s"])
        self.assertGreaterEqual(s["cycles_matched_to_joint_states"], 0.9 * s["cycles"],
                                "too few cycles matched to a measured joint state")
        self.assertEqual(s["not_ok_enabled_cycles"], 0, "cycles with the controller on braked: %s" % s["first_errors"])
        self.assertGreater(s["active_cycles"], 0.5 * s["enabled_cycles"])
        self.assertLessEqual(s["follow_max_excess_m"], FOLLOW_MARGIN, "the end effector left the sphere")
        self.assertTrue(s["returns_inside"], "the end effector never came inside the sphere")
        for r in s["returns_inside"]:
            self.assertLessEqual(r["inside_after_s"], MAX_RETURN_S, "slow return inside: %s" % r)
        off = [p for p in s["phases"] if not p["enabled"]]
        for i in s["out_of_band"]:
            self.assertFalse(i["started_enabled"], "outside the sphere with the controller on: %s" % i)
        moments = {j for j, p in enumerate(off) for i in s["out_of_band"] if p["start"] <= i["start"] < p["end"]}
        self.assertGreaterEqual(len(moments), 2, "expected the two moments outside the sphere with the controller off "
                                "(the initial phase, the pick): %s in %s" % (s["out_of_band"], off))
        self.assertGreaterEqual(s["min_safety_h_m"], -SAFETY_MARGIN, "a link came inside d_safe of the operator")
        self.assertLessEqual(s["max_lateral_speed_m_s"], LATERAL_MARGIN, "the base moved sideways")
        self.assertTrue(s["base_only_modes"] and s["arm_only_modes"])
        self.assertGreaterEqual(s["base_travel_base_only_m"], MIN_BASE_TRAVEL, "the base did not follow")
        self.assertLessEqual(s["arm_travel_base_only_rad"], MAX_ARM_TRAVEL, "the arm moved with w_m >> w_b")
        self.assertLessEqual(s["max_base_speed_arm_only_m_s"], MAX_BASE_SPEED, "the base moved with w_b >> w_m")
        self.assertLessEqual(s["base_travel_arm_only_m"], MAX_BASE_TRAVEL, "the base moved with w_b >> w_m")
        self.assertGreaterEqual(s["arm_travel_arm_only_rad"], MIN_ARM_TRAVEL, "the arm did not follow his hand")
        grip = s["gripper_at_pick"]
        self.assertIsNotNone(grip, "the command script never takes the load (load: carried)")
        rospy.loginfo("check_cbf: gripper at the pick %s, at the place %s", grip, s["gripper_at_place"])
        self.assertLessEqual(grip["distance"], GRIP_TOLERANCE, "the gripper did not reach the load: %s" % grip)
        place = s["gripper_at_place"]
        self.assertIsNotNone(place, "the command script never places the load (load: placed)")
        self.assertLessEqual(place["distance"], GRIP_TOLERANCE, "the load was not placed on its target: %s" % place)


if __name__ == "__main__":
    rospy.init_node("check_cbf")
    rostest.rosrun("rossini_system", "check_cbf", CbfTransport)
