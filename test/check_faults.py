#!/usr/bin/python3
"""rostest checker of the fault campaign (test/faults.test, issue 21 item 1): runs launch/faults.launch once (the
Datalogic composition, every layer of Fig. 4.1, with rossini_sim's fault_injector playing launch/faults/datalogic.yaml)
and asserts, from the injector's faults.json, the run record, run_recorder's recorder.json and the ground-truth tally:
  - every fault was injected while the robot moved;
  - a camera that freezes or falls silent stops the robot (a zero joint command) within two of its frame periods
    plus 100 ms (RS4's watchdog check, one update, one control cycle and the transport: RS4 frame -> command was
    36-44 ms at p95 at this rtf, test/datalogic.test);
  - joint states with NaN get a zero command within two control cycles plus 4 ms;
  - a frozen tracker (identical skeletons with new stamps) stops it within frozen_samples tracker periods, and NaN
    skeletons (ignored) within skeleton_timeout, each plus one staleness check of the shells, two control cycles
    and 50 ms (rossini_perception/config/safety_shells.yaml);
  - silent joint states: the commands cease within two control cycles plus 4 ms (no cycle runs; the robot's own
    command watchdog brakes it), and the execution layer's zero comes within 1.25 input_timeout of wall time
    plus 100 ms of timer lateness (converted to sim time with the rtf);
  - after that bound the robot moves no more while the fault lasts (a hold of another cause, such as an RS4 frame
    that came late, may stop it earlier), and it resumes within 1 s of the fault's end;
  - the killed scheduler is back within 5 s and its run record has one `resumed` event; the robot task in flight
    ends once (no robot attempt failed);
  - the job completes with every task done once and its precedences kept, no robot attempt failed (no task sent
    twice), no process died but the killed one, no ISO/TS 15066 row exceeded, every RS4-stop cycle commanded zero,
    and against the simulator's true human: no link too fast toward him, no contact while moving.

Parameters (private): ~launch, ~runner, ~job, ~execution_overrides (launch/datalogic/execution.yaml: input_timeout),
~out, ~real_time_factor, ~timeout (wall s), ~port.
"""
import json
import os
import sys
import time
import unittest

import rospkg
import rospy
import rostest
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("rossini_cognitive"), "test"))
from check_job_run import check_record  # noqa: E402
from system_run import assert_ground_truth, run_launch  # noqa: E402

CAMERA_PERIOD = 1.0 / 24.0  # [s] rossini_description/cells/datalogic.yaml
CONTROL_PERIOD = 1.0 / 250.0  # [s] the ur10e's 250 Hz in this cell
TRACKER_PERIOD = 1.0 / 240.0  # [s] human_sim's skeleton (rossini_sim/config/human_sim.yaml)


class FaultCampaign(unittest.TestCase):
    def test_faults(self):
        out = rospy.get_param("~out")
        rtf = float(rospy.get_param("~real_time_factor", 0.7))
        with open(rospy.get_param("~execution_overrides")) as f:
            input_timeout = float(yaml.safe_load(f)["input_timeout"])
        with open(rospy.get_param("~job")) as f:
            job = yaml.safe_load(f)
        with open(os.path.join(rospkg.RosPack().get_path("rossini_perception"), "config", "safety_shells.yaml")) as f:
            shells = yaml.safe_load(f)
        t0 = time.time()
        ended, died = run_launch(rospy.get_param("~runner"), rospy.get_param("~launch"), out,
                                 int(rospy.get_param("~port", 11540)), float(rospy.get_param("~timeout", 400.0)),
                                 "fault_injector", ["out:=" + out, "real_time_factor:=%s" % rtf],
                                 outputs=("faults.json", "recorder.json", "ground_truth.json"),
                                 ignore_death=("scheduler",))
        self.assertNotEqual(ended, "timeout", "the campaign did not end; see %s/launch.log" % out)
        self.assertEqual(died, [], "processes died; see %s/launch.log" % out)
        with open(os.path.join(out, "faults.json")) as f:
            campaign = json.load(f)
        self.assertTrue(campaign["job_finished"], "no JOB_FINISHED")
        self.assertTrue(campaign["job_detail"].startswith("completed"), campaign["job_detail"])
        for row in campaign["faults"]:
            rospy.loginfo("check_faults: %s", json.dumps(row))
            what = "%s %s" % (row["kind"], row["target"])
            self.assertTrue(row["injected"], "%s: the robot never moved, the fault was not injected" % what)
            if row["kind"] == "kill":
                self.assertTrue(row["back"] and row["back_s"] < 5.0, "%s: not back within 5 s: %s" % (what, row))
                continue
            self.assertIsNotNone(row["stop_s"], "%s: the robot did not stop" % what)
            if row["target"] == "human":
                # Shells invalid at the frozen_samples-th identical skeleton, or skeleton_timeout after the last good
                # one (NaN skeletons are ignored), published at the next staleness check; 50 ms for the transport.
                detect = shells["frozen_samples"] * TRACKER_PERIOD if row["kind"] == "freeze" else shells["skeleton_timeout"]
                bound = detect + 1.0 / shells["check_rate"] + 2 * CONTROL_PERIOD + 0.05
            elif row["kind"] in ("freeze", "silence"):
                bound = 2 * CAMERA_PERIOD + 0.1
            elif row["kind"] == "nan":
                bound = 2 * CONTROL_PERIOD + 0.004
            else:
                bound = (1.25 * input_timeout + 0.1) * rtf
                self.assertLessEqual(row["last_command_before_stop_s"], 2 * CONTROL_PERIOD + 0.004,
                                     "%s: commands went on after the joint states stopped" % what)
            self.assertLessEqual(row["stop_s"], bound, "%s: stopped after %.3f s, bound %.3f s" % (what, row["stop_s"], bound))
            # Holds of other causes (RS4 frames that come late, issue 14) may stop the robot before the fault is
            # detected; after the bound it must stay stopped until the fault is over.
            last_moving = row["last_moving_in_fault_s"]
            self.assertTrue(last_moving is None or last_moving <= bound,
                            "%s: moved %.3f s into the fault, bound %.3f s" % (what, last_moving or 0.0, bound))
            self.assertIsNotNone(row["resume_s"], "%s: the robot did not resume" % what)
            self.assertLessEqual(row["resume_s"], 1.0, "%s: resumed %.3f s after the fault" % (what, row["resume_s"]))
        detail = dict(kv.split("=", 1) for kv in campaign["job_detail"].split()[1:])
        with open(detail["record"]) as f:
            record = yaml.safe_load(f)
        check_record(self, record, job)
        failed = [e for e in record["executed"] if e["agent"] == "robot" and not e["success"]]
        self.assertEqual(failed, [], "robot attempts failed (a task sent twice?)")
        kills = sum(1 for r in campaign["faults"] if r["kind"] == "kill" and r["target"] == "scheduler")
        resumed = [e for e in record["events"] if e["kind"] == "resumed"]
        self.assertEqual(len(resumed), kills, "resume events: %s" % resumed)
        with open(os.path.join(out, "recorder.json")) as f:
            rec = json.load(f)
        self.assertEqual(rec["iso_row_violations"], 0, "commanded speed toward the human above v_max")
        self.assertEqual(rec["rs4_stop_violations"], 0, "a cycle that used an RS4 stop moved the robot")
        assert_ground_truth(self, out, "faults", rec["control_cycles"], "check_faults")
        rospy.loginfo("check_faults: %d faults, makespan %.1f s, %.0f s wall", len(campaign["faults"]),
                      record["kpis"]["makespan"], time.time() - t0)


if __name__ == "__main__":
    rospy.init_node("check_faults")
    rostest.rosrun("rossini_system", "check_faults", FaultCampaign, sys.argv)
