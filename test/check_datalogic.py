#!/usr/bin/python3
"""rostest checker of the Datalogic use case (test/datalogic.test, thesis section 4.3.2): runs rossini_bringup/launch/datalogic.launch
twice, each with a roslaunch of its own on its own loopback port: the operator late in T1 and T5 with the baseline
scheduler, then with the proposed one (penalty). Every layer of Fig. 4.1 runs: three depth cameras, RS4, the
perception shells and the OE-DTW monitor, the scheduler, the execution layer at 250 Hz. It asserts on the run
records and run_recorder summaries:
  - every task of the job was done once, precedences kept (check_job_run.check_record), in both runs;
  - no process died, other than the scheduler's clean exit;
  - RS4 ran: its separation was valid in > 80 % of its frames and reached the execution layer (RS4 rows in the cycles);
  - the safety invariant of the composition held: no ISO/TS 15066 row (RS4's and the shells') exceeded in any
    control cycle, every cycle that used an RS4 stop commanded zero, and against the simulator's true human
    (ground_truth_monitor, >= 90 % of the cycles checked): no link faster toward him than eq. 3.14's v_max at the
    true distance and speed (Table 4.3), no contact while moving;
  - proposed run: T2 and T6 went to the robot (as the thesis narrates), the proposed makespan is below the
    baseline's, and the baseline kept the nominal assignment (T2 and T6 by the operator).

Parameters (private): ~launch, ~runner (rossini_bringup/scripts/launch_runner.py), ~job, ~out, ~real_time_factor, ~timeout (wall s per
run), ~port (first port; run i uses port + i).
"""
import json
import os
import sys
import time
import unittest

import rospy
import rostest
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import assert_safe_run, read_suite_params, run_launch  # noqa: E402
from check_job_run import check_record  # noqa: E402  (on sys.path through system_run)


def agent_of(record, task):
    """The agent that did `task` successfully, or None."""
    for e in record["executed"]:
        if str(e["task"]) == str(task) and e["success"]:
            return e["agent"]
    return None


class DatalogicUseCase(unittest.TestCase):
    def run_and_check(self, scheduler, job):
        out = os.path.join(self.out, scheduler)
        t0 = time.time()
        args = ["scheduler:=" + scheduler, "out:=" + out, "real_time_factor:=%s" % self.rtf, "snapshots:=false"]
        ended, died = run_launch(self.runner, self.launch, out, self.port + self.runs, self.timeout, "scheduler", args)
        self.runs += 1
        records = [f for f in os.listdir(out) if f.startswith("datalogic_") and f.endswith(".yaml")]
        self.assertTrue(ended != "timeout" and records,
                        "%s: the job did not finish within %.0f s wall; see %s/launch.log" % (scheduler, self.timeout, out))
        self.assertEqual(died, [], "%s: processes died; see %s/launch.log" % (scheduler, out))
        with open(os.path.join(out, records[0])) as f:
            record = yaml.safe_load(f)
        check_record(self, record, job)
        with open(os.path.join(out, "recorder.json")) as f:
            rec = json.load(f)
        rospy.loginfo("check_datalogic: %s: makespan %.1f s in %.0f s wall, %d control cycles, %d RS4 frames (%d valid), "
                      "min RS4 d_min %.3f m, max v/v_max %.3f, %d robot task failures, %d held cycles", scheduler,
                      record["kpis"]["makespan"], time.time() - t0, rec["control_cycles"], rec["separation_frames"],
                      rec["separation_valid_frames"], rec["min_rs4_separation_m"], rec["max_speed_ratio"],
                      sum(1 for r in rec["robot_task_results"] if r["error"] != 0), rec["held_cycles"])
        self.assertGreater(rec["control_cycles"], 1000, "%s: the execution layer hardly ran" % scheduler)
        # RS4 must be in the loop. Not the real-time target of issue 14 item 5: a camera of the sensing manager
        # still falls silent past RS4's watchdog now and then (2-13 % of the frames measured, CI included).
        self.assertGreater(rec["separation_valid_frames"], 0.8 * rec["separation_frames"],
                           "%s: RS4 was invalid in more than 20 %% of its frames" % scheduler)
        self.assertGreater(rec["rs4_row_cycles"], 0, "%s: no control cycle had an RS4 row" % scheduler)
        assert_safe_run(self, out, scheduler, rec, "check_datalogic")
        return record

    def test_datalogic(self):
        read_suite_params(self, 11490, 400.0)
        with open(rospy.get_param("~job")) as f:
            job = yaml.safe_load(f)
        baseline = self.run_and_check("baseline", job)
        proposed = self.run_and_check("penalty", job)
        for t in ("2", "6"):
            self.assertEqual(agent_of(baseline, t), "human", "baseline: T%s should stay with the operator" % t)
            self.assertEqual(agent_of(proposed, t), "robot", "proposed: T%s should go to the robot (thesis 4.3.2)" % t)
        self.assertLess(proposed["kpis"]["makespan"], baseline["kpis"]["makespan"],
                        "the proposed scheduler should finish sooner than the baseline")


if __name__ == "__main__":
    rospy.init_node("check_datalogic")
    rostest.rosrun("rossini_system", "check_datalogic", DatalogicUseCase, sys.argv)
