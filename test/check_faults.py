#!/usr/bin/python3
"""rostest checker of the fault campaigns (test/faults.test, issue 21 item 1): runs rossini_bringup/launch/faults.launch three times,
twice on the Datalogic composition (every layer of Fig. 4.1) and once on the lab composition of section 4.3.1 (the
tracker alone, no cameras), every process respawned when it dies, rossini_sim's fault_injector playing one campaign,
each fault at a seeded random moment while the robot moves, and asserts, from the injector's faults.json, the run
record, run_recorder's recorder.json and the ground-truth tally.

Campaign `datalogic` (sensor faults, rossini_bringup/launch/faults/datalogic.yaml):
  - a camera that freezes, falls silent, delivers its clouds 2x RS4's watchdog late or names a frame without TF
    stops the robot (a zero joint command) within two of its frame periods plus 100 ms (RS4's watchdog check, one
    update, one control cycle and the transport: RS4 frame -> command was 36-44 ms at p95 at this rtf,
    test/datalogic.test);
  - joint states with NaN get a zero command within two control cycles plus what the injector may see late
    (skew(): 10 ms of its /clock reading plus 10 ms of wall time, 17 ms at rtf 0.7, 30 ms at rtf 2);
  - a frozen tracker (identical skeletons with new stamps) stops it within frozen_samples tracker periods, and NaN
    skeletons or skeletons in an unknown frame (refused) within skeleton_timeout, each plus one staleness check of
    the shells, two control cycles and 50 ms (rossini_perception/config/safety_shells.yaml);
  - silent joint states: the commands cease within two control cycles plus the same (no cycle runs; the robot's own
    command watchdog brakes it), and the execution layer's zero comes within 1.25 input_timeout of wall time
    plus 100 ms of timer lateness (converted to sim time with the rtf);
  - a stalled /clock: the execution layer's zero comes within 1.25 input_timeout plus 100 ms of wall time, and no
    motion command while it stands still;
  - after that bound the robot moves no more while the fault lasts (a hold of another cause, such as an RS4 frame
    that came late, may stop it earlier), and it resumes within 1 s of the fault's end.
Campaign `lab` (rossini_bringup/launch/faults/lab.yaml, rtf 2): the tracker and joint-state faults and the stalled clock with the
same bounds (500 Hz control cycles), the scheduler killed while a robot task runs, the human monitor and the run
recorder while the job runs.
Campaign `datalogic_kills` (rossini_bringup/launch/faults/datalogic_kills.yaml): SIGKILL of each process in turn:
  - a nodelet (camera, RS4, shells, execution layer) is unloaded within bondcpp's heartbeat timeout (4 s wall)
    plus 1 s and loaded again within 5 s after that; a plain node (human monitor, run recorder, scheduler) is back
    within 5 s of wall time (times the rtf in sim time);
  - once a safety nodelet is gone the robot moves no more until it is back, after the bound of what it feeds:
    a camera two frame periods plus 100 ms (RS4's watchdog), RS4 or the shells input_timeout plus two control
    cycles and 50 ms (the execution layer's staleness rule); the execution layer gone commands nothing;
  - the robot resumes within 2 s after the nodelet is back;
  - the killed execution layer ends its task at once, as unloaded (one failed robot attempt per kill whose nodelet
    was unloaded while a robot task ran, sent again; a task that succeeded before the unload is not failed),
    the killed recorder resumes its record (one `restarts` span per kill, under its checkpoint period plus 5 s of
    wall time), the killed scheduler resumes
    (one `resumed` event per kill).
Every campaign: the job completes with every task done once and its precedences kept, no robot attempt failed but those of
killed execution layers, no process died but the killed ones, no ISO/TS 15066 row exceeded, every RS4-stop cycle
commanded zero, and against the simulator's true human: no link too fast toward him, no contact while moving.

The job of a composition is rossini_cognitive/jobs/<use case>.yaml, its input_timeout that of
rossini_bringup/launch/<use case>/execution.yaml.
Parameters (private): ~launch, ~runner, ~out (a directory per campaign under it), ~datalogic_real_time_factor,
~lab_real_time_factor, ~timeout (wall s, per campaign), ~port (the campaigns use it and the next two), ~seed.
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
from system_run import assert_ground_truth, run_launch  # noqa: E402
from check_job_run import check_record  # noqa: E402  (on sys.path through system_run)

CAMERA_PERIOD = 1.0 / 24.0  # [s] rossini_description/cells/datalogic.yaml
# [s] control period: the ur10e at 250 Hz in the Datalogic cell (rossini_bringup/launch/datalogic/execution.yaml), at its 500 Hz in
# the lab cell (its model's rate)
CONTROL_PERIODS = {"datalogic": 1.0 / 250.0, "lab": 1.0 / 500.0}
TRACKER_PERIOD = 1.0 / 240.0  # [s] human_sim's skeleton (rossini_sim/config/human_sim.yaml)
BOND_TIMEOUT = 4.0  # [s] of wall time: bondcpp's default heartbeat timeout, after which a manager unloads a nodelet
CLOCK_SKEW = 0.01  # [s] rossini_sim/scripts/fault_injector.py
PYTHON_START = 5.0  # [s] of wall time for a respawned Python node to be back (up to ~2 s seen on this machine)
CHECKPOINT_PERIOD = 2.0  # [s] of sim time: run_recorder's ~checkpoint_period


class FaultCampaign(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(rospkg.RosPack().get_path("rossini_perception"), "config", "safety_shells.yaml")) as f:
            cls.shells = yaml.safe_load(f)

    def use_case(self, use_case):
        """The composition's job, input_timeout (its execution overrides), control period and rtf."""
        self.case = use_case
        self.control_period = CONTROL_PERIODS[use_case]
        self.rtf = float(rospy.get_param("~%s_real_time_factor" % use_case))
        with open(os.path.join(os.path.dirname(rospy.get_param("~launch")), use_case, "execution.yaml")) as f:
            self.input_timeout = float(yaml.safe_load(f)["input_timeout"])
        with open(os.path.join(rospkg.RosPack().get_path("rossini_cognitive"), "jobs", use_case + ".yaml")) as f:
            self.job = yaml.safe_load(f)

    def run_campaign(self, campaign, port_offset):
        out = os.path.join(rospy.get_param("~out"), campaign)
        with open(os.path.join(os.path.dirname(rospy.get_param("~launch")), "faults", campaign + ".yaml")) as f:
            killed = tuple(fault["target"] for fault in yaml.safe_load(f) if fault["kind"] == "kill")
        t0 = time.time()
        ended, died = run_launch(rospy.get_param("~runner"), rospy.get_param("~launch"), out,
                                 int(rospy.get_param("~port", 11540)) + port_offset,
                                 float(rospy.get_param("~timeout", 300.0)), "fault_injector",
                                 ["out:=" + out, "campaign:=" + campaign, "real_time_factor:=%s" % self.rtf,
                                  "seed:=%d" % int(rospy.get_param("~seed", 1))],
                                 outputs=("faults.json", "recorder.json", "ground_truth.json"),
                                 ignore_death=killed)
        self.assertNotEqual(ended, "timeout", "the campaign did not end; see %s/launch.log" % out)
        self.assertEqual(died, [], "processes died; see %s/launch.log" % out)
        with open(os.path.join(out, "faults.json")) as f:
            faults = json.load(f)
        self.assertTrue(faults["job_finished"], "no JOB_FINISHED")
        self.assertTrue(faults["job_detail"].startswith("completed"), faults["job_detail"])
        for row in faults["faults"]:
            rospy.loginfo("check_faults: %s: %s", campaign, json.dumps(row))
            self.assertTrue(row["injected"], "%s %s: the robot never moved, the fault was not injected"
                            % (row["kind"], row["target"]))
        return out, faults, t0

    def check_job(self, out, faults, t0, campaign):
        """What both campaigns assert on the job and the safety tallies."""
        detail = dict(kv.split("=", 1) for kv in faults["job_detail"].split()[1:])
        with open(detail["record"]) as f:
            record = yaml.safe_load(f)
        check_record(self, record, self.job)
        kills = [r["target"] for r in faults["faults"] if r["kind"] == "kill"]
        failed = [e for e in record["executed"] if e["agent"] == "robot" and not e["success"]]
        # A killed execution layer fails the robot task it runs when its nodelet is unloaded (its loader's bond
        # breaks 2-3 s after the kill); a task that succeeded before then is not failed, and one that started or
        # ended within 0.5 s of the unload may go either way (CI at 1eb2926: task 2 succeeded and task 4 started
        # 0.1 s before the unload; task 4 went on with the respawned layer).
        execution_kills = [r for r in faults["faults"] if r["kind"] == "kill" and r["target"] == "execution"]
        near = [r for r in execution_kills if r.get("robot_events_near_gone", 0) > 0]
        in_task = [r for r in execution_kills if r not in near and r.get("robot_task") is not None
                   and not r.get("robot_task_succeeded_before_gone")]
        self.assertTrue(len(in_task) <= len(failed) <= len(in_task) + len(near),
                        "robot attempts failed other than those of a killed execution layer: %s (kills of the "
                        "execution layer while a robot task ran: %s; with a task event within 0.5 s of the unload: %s)"
                        % (failed, in_task, near))
        for e in failed:
            self.assertIn("the execution layer was unloaded", e.get("detail", ""), e)
        resumed = [e for e in record["events"] if e["kind"] == "resumed"]
        self.assertEqual(len(resumed), kills.count("scheduler"), "resume events: %s" % resumed)
        with open(os.path.join(out, "recorder.json")) as f:
            rec = json.load(f)
        self.assertEqual(len(rec["restarts"]), kills.count("run_recorder"), "recorder restarts: %s" % rec["restarts"])
        for span in rec["restarts"]:  # from its last checkpoint until its first cycle back
            self.assertTrue(span["from"] is not None and span["to"] is not None and
                            span["to"] - span["from"] < CHECKPOINT_PERIOD + PYTHON_START * self.rtf,
                            "the recorder's outage: %s (bound %.1f s)" % (span, CHECKPOINT_PERIOD + PYTHON_START * self.rtf))
        self.assertEqual(rec["iso_row_violations"], 0, "commanded speed toward the human above v_max")
        self.assertEqual(rec["rs4_stop_violations"], 0, "a cycle that used an RS4 stop moved the robot")
        assert_ground_truth(self, out, campaign, rec["control_cycles"], "check_faults")
        rospy.loginfo("check_faults: %s: %d faults, makespan %.1f s, %.0f s wall", campaign, len(faults["faults"]),
                      record["kpis"]["makespan"], time.time() - t0)

    def skew(self):
        """[s] of sim time by which the injector may see a command late: 2.5 clock steps of its own reading of /clock,
        plus 10 ms of wall time for a Python subscriber to be scheduled, which count rtf times in sim time (at rtf 2,
        500 Hz, a NaN joint state's zero was seen 6-24 ms after it in four runs)."""
        return CLOCK_SKEW + 0.01 * self.rtf

    def sensor_bound(self, row):
        """[s] from the fault's start within which the robot must have stopped (and after which it stays stopped)."""
        if row["target"] == "human":
            # Shells invalid at the frozen_samples-th identical skeleton, or skeleton_timeout after the last good
            # one (NaN or wrong-frame skeletons are refused), published at the next staleness check; 50 ms transport.
            shells = self.shells
            detect = shells["frozen_samples"] * TRACKER_PERIOD if row["kind"] == "freeze" else shells["skeleton_timeout"]
            return detect + 1.0 / shells["check_rate"] + 2 * self.control_period + 0.05
        if row["target"] == "clock":
            return 1.25 * self.input_timeout + 0.1  # wall time
        if row["kind"] in ("freeze", "silence", "delay", "unknown_frame") and row["target"] != "arm":
            return 2 * CAMERA_PERIOD + 0.1
        if row["kind"] == "nan":
            return 2 * self.control_period + self.skew()
        return (1.25 * self.input_timeout + 0.1) * self.rtf  # silent joint states: the wall-time watchdog

    def check_sensor_faults(self, faults):
        for row in faults["faults"]:
            what = "%s %s" % (row["kind"], row["target"])
            if row["kind"] == "kill":
                self.assertTrue(row["back"] and row["back_s"] < PYTHON_START * self.rtf,
                                "%s: not back within %.1f s: %s" % (what, PYTHON_START * self.rtf, row))
                continue
            bound = self.sensor_bound(row)
            if row["target"] == "clock":
                stop, last_moving = row["stop_wall_s"], row["last_moving_in_fault_wall_s"]
            else:
                stop, last_moving = row["stop_s"], row["last_moving_in_fault_s"]
            self.assertIsNotNone(stop, "%s: the robot did not stop" % what)
            if row["target"] == "arm" and row["kind"] == "silence":
                self.assertLessEqual(row["last_command_before_stop_s"], 2 * self.control_period + self.skew(),
                                     "%s: commands went on after the joint states stopped" % what)
            self.assertLessEqual(stop, bound, "%s: stopped after %.3f s, bound %.3f s" % (what, stop, bound))
            # Holds of other causes (RS4 frames that come late, issue 14) may stop the robot before the fault is
            # detected; after the bound it must stay stopped until the fault is over.
            self.assertTrue(last_moving is None or last_moving <= bound,
                            "%s: moved %.3f s into the fault, bound %.3f s" % (what, last_moving or 0.0, bound))
            self.assertIsNotNone(row["resume_s"], "%s: the robot did not resume" % what)
            self.assertLessEqual(row["resume_s"], 1.0, "%s: resumed %.3f s after the fault" % (what, row["resume_s"]))

    def test_sensor_faults(self):
        self.use_case("datalogic")
        out, faults, t0 = self.run_campaign("datalogic", 0)
        self.check_sensor_faults(faults)
        self.check_job(out, faults, t0, "datalogic")

    def test_lab(self):
        self.use_case("lab")
        out, faults, t0 = self.run_campaign("lab", 2)
        self.check_sensor_faults(faults)
        self.check_job(out, faults, t0, "lab")

    def test_kills(self):
        self.use_case("datalogic")
        out, faults, t0 = self.run_campaign("datalogic_kills", 1)
        feeds = {"rs4": self.input_timeout + 2 * self.control_period + 0.05,
                 "safety_shells": self.input_timeout + 2 * self.control_period + 0.05,
                 "execution": CLOCK_SKEW}
        for row in faults["faults"]:
            what = "kill %s" % row["target"]
            self.assertTrue(row["gone"] and row["back"], "%s: gone %s, back %s%s" % (
                what, row["gone"], row["back"], (": " + row["error"]) if "error" in row else ""))
            if "output" not in row:
                self.assertLess(row["back_s"], PYTHON_START * self.rtf, "%s: back after %.3f s" % (what, row["back_s"]))
                continue
            self.assertLessEqual(row["gone_s"], (BOND_TIMEOUT + 1.0) * self.rtf,
                                 "%s: unloaded %.3f s after its loader died" % (what, row["gone_s"]))
            self.assertLess(row["back_s"] - row["gone_s"], 5.0, "%s: loaded again %.3f s after it was unloaded"
                            % (what, row["back_s"] - row["gone_s"]))
            bound = feeds.get(row["target"], 2 * CAMERA_PERIOD + 0.1)
            last_moving = row["last_moving_down_s"]
            self.assertTrue(last_moving is None or last_moving <= bound,
                            "%s: moved %.3f s after it was gone, bound %.3f s" % (what, last_moving or 0.0, bound))
            self.assertIsNotNone(row["resume_s"], "%s: the robot did not resume" % what)
            self.assertLessEqual(row["resume_s"], 2.0, "%s: resumed %.3f s after it was back" % (what, row["resume_s"]))
        self.check_job(out, faults, t0, "datalogic_kills")


if __name__ == "__main__":
    rospy.init_node("check_faults")
    rostest.rosrun("rossini_system", "check_faults", FaultCampaign, sys.argv)
