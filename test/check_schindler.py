#!/usr/bin/python3
"""rostest checker of the Schindler use case (test/schindler.test, thesis section 4.3.3): runs rossini_bringup/launch/schindler.launch
once (the thesis allows no rescheduling: baseline scheduler) in a roslaunch of its own on a loopback port. Every
layer of Fig. 4.1 runs: three depth cameras, RS4, the perception shells and the OE-DTW monitor, the scheduler, the
execution layer position controlled at T_r = 20 ms. It asserts on the run record and run_recorder's files:
  - every task of the job was done once, precedences kept (check_job_run.check_record); no process died other than
    the scheduler's clean exit;
  - the schedule of the thesis: S_H = {T1, T7, T8}, S_R = {T2, ..., T6}, no reassignment;
  - the execution layer ran at T_r = 20 ms (the median stamp difference of consecutive cycles, within 10 %);
  - RS4 ran: valid in > 80 % of its frames, its rows reached the execution layer;
  - the safety invariant: no ISO/TS 15066 row exceeded, no cycle that used an RS4 stop moved the robot, and
    against the simulator's true human no link faster than eq. 3.14 allows (with T_r = 20 ms), no contact;
  - Fig. 4.17: alpha falls as RS4's d_min falls. Over the recorded moving control cycles (rossini_bringup/scripts/alpha_distance.py):
    the rank correlation of d_min and alpha is > MIN_SPEARMAN, and the mean alpha rises from band to band of d_min
    (below 0.5 m, 0.5-1 m, beyond 1 m; at least MIN_BAND_CYCLES each) by at least BAND_STEP. Bands, not 0.1 m bins:
    within a bin alpha also depends on the robot's direction and on the operator's speed, and a bin's mean moved by
    0.1 between runs. Session 12: means 0.00, 0.52, 0.86 (Spearman 0.77).

Parameters (private): ~launch, ~runner (rossini_bringup/scripts/launch_runner.py), ~job, ~out, ~real_time_factor, ~timeout (wall s),
~port.
"""
import os
import sys
import unittest

import rospy
import rostest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from system_run import assert_fixed_allocation, run_fixed_allocation_use_case  # noqa: E402
import alpha_distance  # noqa: E402  (rossini_bringup/scripts, on sys.path through system_run)

THESIS_SCHEDULE = {"human": ["1", "7", "8"], "robot": ["2", "3", "4", "5", "6"]}  # section 4.3.3
CONTROL_PERIOD_S = 0.02  # T_r (rossini_bringup/launch/schindler/execution.yaml: rate 50 Hz)
MIN_SPEARMAN = 0.3
MIN_BAND_CYCLES = 30
BAND_STEP = 0.1


class SchindlerUseCase(unittest.TestCase):
    def test_schindler(self):
        out, record, done, rec, wall = run_fixed_allocation_use_case(self, "schindler", 11495, 400.0)
        samples = alpha_distance.pairs(out)
        binned = alpha_distance.bins(samples)
        bands = alpha_distance.bands(samples)
        rho = alpha_distance.spearman(samples)
        rospy.loginfo("check_schindler: makespan %.1f s in %.0f s wall, %d control cycles, %d RS4 frames (%d valid), "
                      "min RS4 d_min %.3f m, max v/v_max %.3f, %d robot task failures, %d held cycles; alpha against "
                      "d_min: %d moving cycles, Spearman %s, bands %s, bins %s", record["kpis"]["makespan"], wall,
                      rec["control_cycles"], rec["separation_frames"], rec["separation_valid_frames"],
                      rec["min_rs4_separation_m"], rec["max_speed_ratio"],
                      sum(1 for r in rec["robot_task_results"] if r["error"] != 0), rec["held_cycles"], len(samples),
                      "-" if rho is None else "%.2f" % rho,
                      ", ".join("[%.1f, %.1f) n %d alpha %s" % (b[0], b[1], b[2], "-" if b[3] is None else "%.2f" % b[3])
                                for b in bands),
                      ", ".join("[%.1f, %.1f) n %d alpha %.2f" % b for b in binned))

        assert_fixed_allocation(self, "schindler", out, done, rec, THESIS_SCHEDULE, CONTROL_PERIOD_S, 1000)

        self.assertGreater(len(samples), 200, "too few moving control cycles with an RS4 distance")
        self.assertIsNotNone(rho)
        self.assertGreater(rho, MIN_SPEARMAN, "alpha does not fall with d_min (Spearman %.2f)" % rho)
        for lo, hi, n, _ in bands:
            self.assertGreaterEqual(n, MIN_BAND_CYCLES, "too few moving cycles with d_min in [%.1f, %.1f) m" % (lo, hi))
        for near, far in zip(bands[:-1], bands[1:]):
            self.assertGreaterEqual(far[3] - near[3], BAND_STEP,
                                    "mean alpha %.2f with d_min in [%.1f, %.1f) m is not below the %.2f farther out" % (
                                        near[3], near[0], near[1], far[3]))


if __name__ == "__main__":
    rospy.init_node("check_schindler")
    rostest.rosrun("rossini_system", "check_schindler", SchindlerUseCase, sys.argv)
