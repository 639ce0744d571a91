#!/usr/bin/python3
"""rostest checker of the Whirlpool use case (test/whirlpool.test, thesis section 4.3.3): runs rossini_bringup/launch/whirlpool.launch
once (the thesis allows no rescheduling: baseline scheduler) in a roslaunch of its own on a loopback port. Every
layer of Fig. 4.1 runs: three depth cameras, RS4, the perception shells and the OE-DTW monitor, the scheduler, the
execution layer position controlled at T_r = 100 ms. It asserts on the run record and run_recorder's files:
  - every task of the job was done once, precedences kept (check_job_run.check_record); no process died other than
    the scheduler's clean exit;
  - the schedule of the thesis: S_H = {T5}, S_R = {T1, T2, T3, T4, T6}, no reassignment;
  - the execution layer ran at T_r = 100 ms (the median stamp difference of consecutive cycles, within 10 %);
  - RS4 ran: valid in > 80 % of its frames, its rows reached the execution layer;
  - the safety invariant: no ISO/TS 15066 row exceeded, no cycle that used an RS4 stop moved the robot, and
    against the simulator's true human no link faster than eq. 3.14 allows (with T_r = 100 ms), no contact;
  - the cyan zone (human only, Fig. 4.11b): in no control cycle did a link of the true robot reach into it;
  - Fig. 4.13: the robot stopped in T6 while the operator was still at the gripper (he stays 4 s after screwing,
    rossini_bringup/launch/whirlpool/human_start.yaml): a stop (rossini_bringup/scripts/task_stop.py) of at least MIN_STOP_S starting within
    STOP_WITHIN_S of T6's start, with RS4's d_min median below STOP_NEAR_M, after which the robot went on and T6
    succeeded. Session 13: 6.1 s from T6's start, d_min median 0.10 m.

Parameters (private): ~launch, ~runner (rossini_bringup/scripts/launch_runner.py), ~job, ~out, ~real_time_factor, ~timeout (wall s),
~port.
"""
import json
import os
import sys
import unittest

import rospy
import rostest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from system_run import assert_fixed_allocation, run_fixed_allocation_use_case  # noqa: E402
import task_stop  # noqa: E402  (rossini_bringup/scripts, on sys.path through system_run)

THESIS_SCHEDULE = {"human": ["5"], "robot": ["1", "2", "3", "4", "6"]}  # section 4.3.3
CONTROL_PERIOD_S = 0.1  # T_r (rossini_bringup/launch/whirlpool/execution.yaml: rate 10 Hz)
MIN_STOP_S = 2.0        # [s] the operator stays 4 s at the machine when T6 starts
STOP_WITHIN_S = 1.0     # [s] from T6's start
STOP_NEAR_M = 0.5       # [m] RS4's d_min during the stop: he is at the gripper


class WhirlpoolUseCase(unittest.TestCase):
    def test_whirlpool(self):
        out, record, done, rec, wall = run_fixed_allocation_use_case(self, "whirlpool", 11496, 300.0)
        with open(os.path.join(out, "ground_truth.json")) as f:
            truth = json.load(f)
        window = task_stop.task_window(record, "6")
        stop = task_stop.longest_stop(out, window[0], window[1]) if window else None
        rospy.loginfo("check_whirlpool: makespan %.1f s in %.0f s wall, %d control cycles (period median %.3f s), %d RS4 "
                      "frames (%d valid), max v/v_max %.3f, %d robot task failures; cyan zone: %d intrusions, closest "
                      "link %.3f m; T6 %s, its stop %s", record["kpis"]["makespan"], wall,
                      rec["control_cycles"], rec["control_period"]["median_s"], rec["separation_frames"],
                      rec["separation_valid_frames"], rec["max_speed_ratio"],
                      sum(1 for r in rec["robot_task_results"] if r["error"] != 0), truth["zone_intrusions"],
                      truth["min_zone_clearance_m"] if truth["min_zone_clearance_m"] is not None else float("nan"),
                      window, stop)

        assert_fixed_allocation(self, "whirlpool", out, done, rec, THESIS_SCHEDULE, CONTROL_PERIOD_S, 200)

        self.assertEqual(truth["forbidden_zones"], 1, "the cell's cyan zone was not watched")
        self.assertEqual(truth["zone_intrusions"], 0,
                         "a link reached into the cyan zone: %s" % "; ".join(truth["first_intrusions"]))
        self.assertGreater(truth["min_zone_clearance_m"], 0.0)

        self.assertIsNotNone(window, "T6 was not run")
        self.assertTrue(window[2], "T6 did not succeed")
        self.assertIsNotNone(stop, "the robot never stopped in T6 (thesis Fig. 4.13)")
        self.assertGreaterEqual(stop["duration_s"], MIN_STOP_S, "the stop in T6 was short: %s" % stop)
        self.assertLessEqual(stop["start_s"] - window[0], STOP_WITHIN_S,
                             "the stop came %.1f s into T6, not while the operator was at the gripper" % (
                                 stop["start_s"] - window[0]))
        self.assertIsNotNone(stop["rs4_d_min_median_m"])
        self.assertLess(stop["rs4_d_min_median_m"], STOP_NEAR_M, "the operator was not near while it stopped: %s" % stop)
        self.assertTrue(stop["moved_after"], "the robot did not go on after the stop")


if __name__ == "__main__":
    rospy.init_node("check_whirlpool")
    rostest.rosrun("rossini_system", "check_whirlpool", WhirlpoolUseCase, sys.argv)
