#!/usr/bin/python3
"""rostest checker of the work shift of thesis section 2.7 (test/workshift.test): runs rossini_bringup/launch/workshift.launch
three times, each with a roslaunch of its own on its own loopback port:
  - rescheduling: J1 then J2 with the dynamic scheduler of Alg. 1-3, the operator slow in level 1 of J1;
  - baseline: J1 alone without rescheduling, the same operator;
  - communication: J1 then J2 with the nominal operator, who delegates T5 (workshift_checks.COMMUNICATION) and reassigns T2 when
    the robot starts T1.
It asserts:
  - every task of every job was done once, precedences kept (check_job_run.check_record); no process died;
    no ISO/TS 15066 row exceeded in any control cycle;
  - with the slow operator Alg. 2 anticipated a robot task into level 1, and the rescheduled J1 ends no later
    than the baseline (within 2 s). It cannot end much sooner here: the operator's own tasks (T7-T9, which the
    robot cannot do, and T5) are the critical path of J1 in both runs (rossini_bringup/scripts/workshift_report.py says why);
  - J2's assignment after the slow J1 keeps the estimated K_1,av <= K_1,av,max;
  - communication: T5 was done by the robot, T2 by the human;
  - J2's assignment has a pause exactly when its average weight needs one (workshift_checks.pause_needed).

Parameters (private): ~launch (rossini_bringup/launch/workshift.launch), ~runner (rossini_bringup/scripts/launch_runner.py), ~j1, ~j2 (job files),
~out, ~real_time_factor, ~timeout (wall s per run), ~port (first port; run i uses port + i).
"""
import json
import os
import sys
import unittest

import rospy
import rostest
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import read_suite_params, run_launch  # noqa: E402
from check_job_run import check_record  # noqa: E402  (on sys.path through system_run)
import workshift_checks as ws  # noqa: E402

class WorkShift(unittest.TestCase):
    def run_and_check(self, name):
        out = os.path.join(self.out, name)
        args, jobs = ws.run_args(name, self.j1_file, self.j2_file)
        args += ["out:=" + out, "real_time_factor:=%s" % self.rtf, "snapshots:=false"]
        scheduler = ws.scheduler_of(name)
        _, died = run_launch(self.runner, self.launch, out, self.port + self.runs, self.timeout, "scheduler", args,
                             outputs=("J1_%s.yaml" % scheduler, "J2_%s.yaml" % scheduler, "recorder.json"))
        self.runs += 1
        self.assertEqual(died, [], "%s: processes died; see %s/launch.log" % (name, out))
        for job_name, job in (("J1", self.j1), ("J2", self.j2))[:jobs]:
            record = ws.load_record(out, job_name, scheduler)
            self.assertIsNotNone(record, "%s: no run record of %s; see %s/launch.log" % (name, job_name, out))
            check_record(self, record, job)
            rospy.loginfo("check_workshift: %s %s: makespan %.1f s, robot idle %.1f s, K_1 after %.2f", name, job_name,
                          record["kpis"]["makespan"], record["kpis"]["robot_idle"], record["job_quality"]["weight"])
        with open(os.path.join(out, "recorder.json")) as f:
            rec = json.load(f)
        self.assertEqual(rec["iso_row_violations"], 0, "%s: commanded speed toward the human above v_max" % name)
        return out

    def test_work_shift(self):
        read_suite_params(self, 11460, 400.0)
        self.j1_file, self.j2_file = rospy.get_param("~j1"), rospy.get_param("~j2")
        with open(self.j1_file) as f:
            self.j1 = yaml.safe_load(f)
        with open(self.j2_file) as f:
            self.j2 = yaml.safe_load(f)
        dirs = {name: self.run_and_check(name) for name in ws.RUNS}
        f = ws.figures(dirs)
        rospy.loginfo("check_workshift: %s", json.dumps(f, sort_keys=True))
        self.assertTrue(f["j1_anticipated"], "Alg. 2 anticipated no robot task in J1")
        self.assertLessEqual(f["j1_rescheduling_makespan"], f["j1_baseline_makespan"] + 2.0,
                             "the rescheduled J1 should not end later than the baseline")
        self.assertLessEqual(f["j2_estimated_k1"], ws.K_MAX + 1e-6, "J2's assignment exceeds K_1,av,max")
        self.assertEqual(f["comm_t5_by"], "robot", "communication: the delegated T5 was not done by the robot")
        self.assertEqual(f["comm_t2_by"], "human", "communication: the reassigned T2 was not done by the human")
        for run, j2_key in (("rescheduling", "j2_pause"), ("communication", "comm_j2_pause")):
            j1 = ws.load_record(dirs[run], "J1", "rescheduling")
            j2 = ws.load_record(dirs[run], "J2", "rescheduling")
            needed = ws.pause_needed(j2, self.j2, j1)
            self.assertEqual(f[j2_key] > 1e-3, needed, "%s: J2's pause of %.2f s, but a pause is %s" %
                             (run, f[j2_key], "needed" if needed else "not needed"))


if __name__ == "__main__":
    rospy.init_node("check_workshift")
    rostest.rosrun("rossini_system", "check_workshift", WorkShift, sys.argv)
