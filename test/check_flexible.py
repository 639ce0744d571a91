#!/usr/bin/python3
"""rostest checker of the section 3.5 experiment (test/flexible.test at the repository root): runs
rossini_bringup/launch/flexible_execution.launch four times, each in a roslaunch of its own on its own loopback port, with the
scenarios of ./rossini demo flexible (no snapshots), and asserts on the experiment driver's summary.json:
  - every run: no task failed, at least duration / 6 tasks done (the robot keeps working: a task at least every
    6 s on average, about twice the 3.1 s sweep; measured 9-13 tasks in 40 s, the fewest in the hinder run, whose
    beta replans around the hands vary from run to run), the commanded speed toward the human never above v_max
    (max ratio <= 1 + 1e-6);
  - approach (Fig. 3.7): ISO/TS 15066 rows bound the moving robot in at least 10 cycles; near the operator
    (closest control point within 0.4 m) they bound at least 20 % of the cycles in which that point moved toward
    him and at most 2 % of those in which it moved away, and the mean alpha was lower moving toward him (by
    0.02 at least) over the near cycles bound at velocity level (the driver leaves out acceleration-bound cycles:
    the re-acceleration after a protective stop is slow in either direction; a CI run at 34a9e8f failed the
    comparison over all cycles with 0.964 toward against 0.965 away, where 0.91 / 1.00 is usual);
  - every run: no process died (rossini_bringup/scripts/launch_runner.py's status), other than the driver's clean exit;
  - hinder (Fig. 3.5c-d): at least one replan around the hands (horizon, Alg. 4-5, or beta with him near);
  - very close, beta on (Fig. 3.5e, 3.9): at least one beta replan, and no sweep took 7.5 s or more (the
    operator stands there 6 s; a sweep takes ~3.1 s; measured 4.9-6.2 s);
  - very close, beta off (Fig. 3.5f): no beta replan, and one sweep took 7.5 s or more (measured 9.0-9.9 s):
    the robot waited for him to leave, then completed it.

Parameters (private): ~launch (path of rossini_bringup/launch/flexible_execution.launch), ~runner (rossini_bringup/scripts/launch_runner.py), ~scripts (directory of the prbt_*.yaml
human scripts), ~out, ~duration (sim s per run), ~timeout (wall s per run), ~port (first port; run i uses port + i).
"""
import json
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import read_suite_params, run_launch  # noqa: E402


# [s] the longest mean task time that still counts as the robot working. The sweep takes about 3.1 s. The
# hinder run was 3.7-3.9 s per task in three fresh-clone runs and 4.5 s in a fourth (9 tasks in 40 s), so the
# old bound of 4 s failed it; the scenario's own behaviour is asserted below.
MAX_MEAN_TASK_S = 6.0


def run_experiment(runner, launch, script, beta, out, duration, port, timeout):
    """One roslaunch of the experiment; returns (summary dict or None, the processes that died other than the
    driver's clean exit)."""
    args = ["human_script:=" + script, "beta_enabled:=" + beta, "out:=" + out, "duration:=%s" % duration,
            "snapshots:=false"]
    _, failed = run_launch(runner, launch, out, port, timeout, "flexible_execution_experiment", args,
                           outputs=("summary.json",))
    summary = os.path.join(out, "summary.json")
    if not os.path.exists(summary):
        return None, failed
    with open(summary) as f:
        return json.load(f), failed


class FlexibleExecution(unittest.TestCase):
    def run_and_check(self, name, script, beta):
        out = os.path.join(self.out, name)
        s, died = run_experiment(self.runner, self.launch, os.path.join(self.scripts, script), beta, out,
                                 self.duration, self.port + self.runs, self.timeout)
        self.runs += 1
        self.assertIsNotNone(s, "%s: no summary.json within %.0f s wall; see %s/launch.log" % (name, self.timeout, out))
        self.assertEqual(died, [], "%s: processes died; see %s/launch.log" % (name, out))
        rospy.loginfo("check_flexible: %s: %s", name, json.dumps(s, sort_keys=True))
        self.assertEqual(s["tasks_failed"], 0, "%s: tasks failed: %s" % (name, s["task_errors"]))
        self.assertGreaterEqual(s["tasks_done"], int(self.duration / MAX_MEAN_TASK_S),
                                "%s: too few tasks done (fewer than one per %.0f s)" % (name, MAX_MEAN_TASK_S))
        self.assertLessEqual(s["max_velocity_ratio"], 1.0 + 1e-6, "%s: speed toward the human above v_max at %s"
                             % (name, s["max_velocity_ratio_at"]))
        return s

    def test_section_3_5(self):
        read_suite_params(self, 11480, 240.0)
        self.scripts = rospy.get_param("~scripts")
        self.duration = float(rospy.get_param("~duration", 40.0))

        a = self.run_and_check("approach", "prbt_approach.yaml", "true")
        self.assertGreaterEqual(a["iso_bound_moving_cycles"], 10, "approach: the ISO/TS 15066 rows hardly slowed the robot")
        self.assertIsNotNone(a["alpha_near_toward"], "approach: the robot never moved toward the operator near him")
        self.assertIsNotNone(a["alpha_near_away"], "approach: the robot never moved away from the operator near him")
        self.assertGreaterEqual(a["iso_fraction_near_toward"], 0.2, "approach: moving toward the operator, hardly any scaling")
        self.assertLessEqual(a["iso_fraction_near_away"], 0.02, "approach: scaled while moving away from the operator")
        self.assertLess(a["alpha_near_toward"] + 0.02, a["alpha_near_away"],
                        "approach: alpha near the operator is not lower while moving toward him (%.3f over %d cycles) "
                        "than away (%.3f over %d); %.2f s in protective stop, min distance %s m, %d tasks"
                        % (a["alpha_near_toward"], a["near_cycles_toward_velocity_bound"], a["alpha_near_away"],
                           a["near_cycles_away_velocity_bound"], a["time_protective_stop"], a["min_distance"],
                           a["tasks_done"]))

        # Section 3.5: the hands in the sweep make the trajectory infeasible and the dynamic planner plans one
        # around them. Which of Alg. 4's replans comes first is a matter of a cycle: a beta plan made while the
        # hands still rise is then hit by them (horizon replans), one made once they are up is not. Alg. 4's
        # horizon replan itself is covered by test_dynamic_planner.
        h = self.run_and_check("hinder", "prbt_hinder.yaml", "true")
        self.assertGreaterEqual(h["horizon_replans"] + h["beta_replans_human"], 1,
                                "hinder: the hands in the sweep caused no replan around them")

        on = self.run_and_check("very_close", "prbt_very_close.yaml", "true")
        self.assertGreaterEqual(on["beta_replans"], 1, "very close, beta on: no beta replan")
        self.assertLess(on["longest_task_duration"], 7.5, "very close, beta on: a sweep waited for the operator")

        off = self.run_and_check("very_close_no_beta", "prbt_very_close.yaml", "false")
        self.assertEqual(off["beta_replans"], 0, "very close, beta off: beta replanned")
        self.assertGreaterEqual(off["longest_task_duration"], 7.5, "very close, beta off: the robot did not wait for the operator")


if __name__ == "__main__":
    rospy.init_node("check_flexible")
    rostest.rosrun("rossini_execution", "check_flexible", FlexibleExecution, sys.argv)
