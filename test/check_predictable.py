#!/usr/bin/python3
"""rostest checker of the section 6.1.4 experiments (test/predictable.test at the repository root): runs
rossini_bringup/launch/predictable.launch four times, every run in a roslaunch of its own on its own loopback port: past
the obstacles with a confident operator (lambda_h 0.3 m, large cubes) and an unconfident one (lambda_h 0.05 m), who
stands at the edge of the path (rossini_bringup/launch/predictable/operator_approach.yaml), then without the obstacles
(Table 6.1) the confident one and chapter 3's flexible execution layer, the operator beside the path
(operator_beside.yaml). Asserts on the driver's summary.json
(rossini_mobile/scripts/predictable_experiment.py):
  - every run: the robot reached q_f within ~duration, no process died;
  - every run of the proposed planner: the ISO/TS 15066 rows (3.14) of every
    control point were kept on every cycle (the speed toward the operator at most v_max + 0.1 mm/s: the rows hold
    within the QP's tolerance; a CI run at 05aa918 failed an earlier ratio check on a row at v_max = 0), the
    operator constrained the robot (at least 5 ISO-bound cycles), no control point farther from its nominal path
    than a cube's diagonal (sqrt(3) lambda_h), and no cycle stopped for bad input after the goal;
  - confident against unconfident (Fig. 6.4-6.6): the confident robot deviates from its path farther than the
    unconfident one's cubes allow and arrives at least 0.5 s sooner (measured in session 26: 8.63-8.93 s and 0.176 m
    against 11.31-11.76 s and 0.039 m), the unconfident one stays within its small cubes (deviation at most
    sqrt(3) 0.05 m);
  - Table 6.1: without the obstacles the proposed planner's end effector path is not longer than chapter 3's (within
    2 cm) and its time at least 1 s shorter (measured in session 26: 2.92 against 4.26-8.86 m and 5.80-5.87 against
    10.68-17.13 s, chapter 3 replanning round the operator once), and chapter 3 replanned at least once.

Parameters (private): ~launch, ~runner, ~out, ~duration (sim s after the goal), ~timeout (wall s per run), ~port.
"""
import json
import math
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import read_suite_params, run_launch  # noqa: E402

CONFIDENT, UNCONFIDENT = 0.3, 0.05   # [m] lambda_h
MIN_GAIN = 0.5                       # [s] the confident robot's lead at q_f
MAX_ISO_EXCESS = 1e-4                # [m/s] speed toward the operator over v_max: OSQP's tolerance, not a margin
# Table 6.1, the proposed planner against chapter 3. Measured in session 17 over eight runs: 5.33-5.40 s against
# 9.26-16.78 s (one chapter 3 run did not finish within 20 s: the suite allows 40 s), and 2.91 m against 2.98-8.94 m
# of end effector path. Chapter 3's path depends on its unseeded replans around the operator (one replan nearly
# straight gave 2.98 m), so the path is asserted not longer, within the path measure's 2 cm; the time by 1 s.
PATH_TOLERANCE, MIN_TIME_GAIN = 0.02, 1.0   # [m], [s]


class Predictable(unittest.TestCase):
    def run_one(self, name, lambda_h, controller="predictable", obstacles=True):
        out = os.path.join(self.out, name)
        args = ["out:=" + out, "lambda_h:=%s" % lambda_h, "duration:=%s" % self.duration, "controller:=" + controller,
                "obstacles:=%s" % ("true" if obstacles else "false")]
        _, died = run_launch(self.runner, self.launch, out, self.port + self.runs, self.timeout, "predictable_experiment",
                             args, outputs=("summary.json",))
        self.runs += 1
        path = os.path.join(out, "summary.json")
        self.assertTrue(os.path.exists(path), "%s: no summary.json within %.0f s wall; see %s/launch.log"
                        % (name, self.timeout, out))
        with open(path) as f:
            s = json.load(f)
        rospy.loginfo("check_predictable: %s: %s", name, json.dumps(s, sort_keys=True))
        self.assertEqual(died, [], "%s: processes died; see %s/launch.log" % (name, out))
        self.assertTrue(s["finished"], "%s: q_f not reached within %.0f s after the goal (%s)"
                        % (name, self.duration, s.get("reason", "")))
        if controller != "predictable":
            return s
        self.assertLessEqual(s["max_iso_excess"], MAX_ISO_EXCESS, "%s: a link %.2g m/s faster toward the operator than "
                             "v_max at t = %s s" % (name, s["max_iso_excess"], s["max_iso_excess_at"]))
        self.assertGreaterEqual(s["iso_bound_cycles"], 5, "%s: the operator hardly constrained the robot" % name)
        self.assertLessEqual(s["max_path_deviation"], math.sqrt(3.0) * lambda_h + 1e-3,
                             "%s: a control point left its cubes (deviation %.3f m, lambda_h %.2f m)"
                             % (name, s["max_path_deviation"], lambda_h))
        self.assertEqual([e for e in s["errors"] if e != "no goal yet"], [], "%s: stopped for %s" % (name, s["errors"]))
        return s

    def test_section_6_1_4(self):
        read_suite_params(self, 11520, 150.0)
        self.duration = float(rospy.get_param("~duration", 40.0))
        c = self.run_one("confident", CONFIDENT)
        u = self.run_one("unconfident", UNCONFIDENT)
        self.assertGreater(c["max_path_deviation"], math.sqrt(3.0) * UNCONFIDENT,
                           "the confident robot (%.3f m) did not leave its path farther than the unconfident one may"
                           % c["max_path_deviation"])
        self.assertLess(c["time_to_goal"] + MIN_GAIN, u["time_to_goal"],
                        "the confident robot (%.2f s) is not faster to q_f than the unconfident one (%.2f s)"
                        % (c["time_to_goal"], u["time_to_goal"]))
        o = self.run_one("open", CONFIDENT, obstacles=False)
        f = self.run_one("chapter3", CONFIDENT, controller="flexible", obstacles=False)
        self.assertGreaterEqual(f["replans"], 1, "chapter 3 did not replan around the operator")
        self.assertLessEqual(o["end_effector_path"], f["end_effector_path"] + PATH_TOLERANCE,
                             "Table 6.1: the proposed end effector path (%.2f m) is longer than chapter 3's (%.2f m)"
                             % (o["end_effector_path"], f["end_effector_path"]))
        self.assertLess(o["time_to_goal"] + MIN_TIME_GAIN, f["time_to_goal"],
                        "Table 6.1: the proposed planner (%.2f s) is not faster than chapter 3 (%.2f s)"
                        % (o["time_to_goal"], f["time_to_goal"]))


if __name__ == "__main__":
    rospy.init_node("check_predictable")
    rostest.rosrun("rossini_system", "check_predictable", Predictable, sys.argv)
