#!/usr/bin/python3
"""rostest checker of the lab use case (test/lab.test): runs rossini_bringup/launch/lab.launch three times,
each with a roslaunch of its own on its own loopback port: the slow human with the baseline scheduler, then with
the proposed one (penalty), then the human who hinders the robot (~hinder_script) with the proposed one. It asserts
on their run records and run_recorder summaries:
  - every task of the job was done once, precedences kept (check_job_run.check_record), in every run;
  - no process died in any run (rossini_bringup/scripts/launch_runner.py's status), other than the scheduler's clean exit;
  - the safety invariant held in every run: no ISO/TS 15066 row exceeded (commanded speed toward the human
    <= v_max + 1e-9 in every control cycle), every cycle that used an RS4 stop commanded zero, and against the
    simulator's true human (ground_truth_monitor, >= 90 % of the cycles): no link faster toward him than eq. 3.14's
    v_max at the true distance and speed (Table 4.3), no contact while moving;
  - slow human: the proposed makespan is below the baseline's;
  - proposed scheduler, both runs (isHA): no robot task started while the human was working at a task of the
    same area;
  - hinder (isFA): the robot failed a task, the scheduler marked its area failed and gave the robot a task of
    another area next (the baseline would retry the same task), and the failed task was done later.

Parameters (private): ~lab_launch (path of rossini_bringup/launch/lab.launch), ~runner (rossini_bringup/scripts/launch_runner.py), ~job, ~hinder_script, ~out, ~real_time_factor,
~timeout (wall s per run), ~port (first port; run i uses port + i).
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


def run_lab(runner, launch, scheduler, out, rtf, port, timeout, human_script=None):
    """One lab run (the scheduler is required: the launch ends with the job); returns (the run record's path or
    None, the processes that died other than the scheduler's clean exit)."""
    args = ["scheduler:=" + scheduler, "out:=" + out, "real_time_factor:=%s" % rtf, "snapshots:=false"]
    if human_script:
        args.append("human_script:=" + human_script)
    ended, failed = run_launch(runner, launch, out, port, timeout, "scheduler", args)
    if ended == "timeout":
        return None, failed
    records = [f for f in os.listdir(out) if f.startswith("lab_") and f.endswith(".yaml")]
    return (os.path.join(out, records[0]) if records else None), failed


def task_areas(job):
    """Task id -> area id ("" when the task has none)."""
    return {str(t["id"]): str(t.get("area", "")) for t in job["tasks"]}


def robot_starts_in_human_area(record, job):
    """Robot tasks of the executed schedule that started while the human worked at a task of the same area."""
    area = task_areas(job)
    human = [e for e in record["executed"] if e["agent"] == "human"]
    bad = []
    for r in record["executed"]:
        if r["agent"] != "robot" or not area.get(str(r["task"])):
            continue
        for h in human:
            if area.get(str(h["task"])) == area[str(r["task"])] and h["start"] < r["start"] < h["end"]:
                bad.append("robot task %s at %.1f s in area %s while the human did task %s (%.1f-%.1f s)"
                           % (r["task"], r["start"], area[str(r["task"])], h["task"], h["start"], h["end"]))
    return bad


class LabUseCase(unittest.TestCase):
    def run_and_check(self, name, scheduler, job, human_script=None):
        """One lab run; asserts the job and the safety invariant; returns (record, recorder summary)."""
        out = os.path.join(self.out, name)
        t0 = time.time()
        record_file, died = run_lab(self.runner, self.launch, scheduler, out, self.rtf, self.port + self.runs, self.timeout,
                                    human_script)
        self.runs += 1
        self.assertIsNotNone(record_file, "%s: the job did not finish within %.0f s wall; see %s/launch.log" % (name, self.timeout, out))
        self.assertEqual(died, [], "%s: processes died; see %s/launch.log" % (name, out))
        with open(record_file) as f:
            record = yaml.safe_load(f)
        check_record(self, record, job)
        with open(os.path.join(out, "recorder.json")) as f:
            rec = json.load(f)
        rospy.loginfo("check_lab: %s: makespan %.1f s in %.0f s wall, %d control cycles, max v/v_max %.3f, %d replans, "
                      "%d robot task failures", name, record["kpis"]["makespan"], time.time() - t0, rec["control_cycles"],
                      rec["max_speed_ratio"], rec["replans"], sum(1 for r in rec["robot_task_results"] if r["error"] != 0))
        self.assertGreater(rec["control_cycles"], 1000, "%s: the execution layer hardly ran" % name)
        assert_safe_run(self, out, name, rec, "check_lab")
        return record, rec

    def test_lab_scenarios(self):
        read_suite_params(self, 11470, 400.0, launch_param="~lab_launch")
        with open(rospy.get_param("~job")) as f:
            job = yaml.safe_load(f)
        area = task_areas(job)

        baseline, _ = self.run_and_check("slow_baseline", "baseline", job)
        proposed, _ = self.run_and_check("slow_penalty", "penalty", job)
        self.assertLess(proposed["kpis"]["makespan"], baseline["kpis"]["makespan"],
                        "the proposed scheduler should finish the slow-human job sooner than the baseline")
        self.assertEqual(robot_starts_in_human_area(proposed, job), [], "slow human, proposed scheduler: isHA not kept")

        hinder, _ = self.run_and_check("hinder_penalty", "penalty", job, rospy.get_param("~hinder_script"))
        self.assertEqual(robot_starts_in_human_area(hinder, job), [], "hinder, proposed scheduler: isHA not kept")
        robot = [e for e in hinder["executed"] if e["agent"] == "robot"]
        failed = [i for i, e in enumerate(robot) if not e["success"]]
        self.assertTrue(failed, "hinder: no robot task failed; the operator did not hinder the robot (executed: %s)" % robot)
        first = robot[failed[0]]
        self.assertTrue(any("marked failed (isFA)" in ev["what"] and ev["time"] >= first["end"] - 0.5 for ev in hinder["events"]),
                        "hinder: no isFA event after robot task %s failed at %.1f s" % (first["task"], first["end"]))
        later = [e for e in robot[failed[0] + 1:] if e["task"] != "home"]
        self.assertTrue(later, "hinder: the robot did nothing after its failure")
        self.assertNotEqual(area[str(later[0]["task"])], area[str(first["task"])],
                            "hinder: after robot task %s failed in area %s the robot's next task %s is in the same area"
                            % (first["task"], area[str(first["task"])], later[0]["task"]))
        self.assertTrue(any(str(e["task"]) == str(first["task"]) and e["success"] and e["start"] > first["end"]
                            for e in hinder["executed"]), "hinder: the failed task %s was never done" % first["task"])


if __name__ == "__main__":
    rospy.init_node("check_lab")
    rostest.rosrun("rossini_cognitive", "check_lab", LabUseCase, sys.argv)
