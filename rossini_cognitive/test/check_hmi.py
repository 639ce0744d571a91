#!/usr/bin/python3
"""rostest for the hmi command line: refusals with reasons, an accepted delegate, a flood of commands refused by
the scheduler's rate limit, and a completed job."""
import subprocess
import sys
import time
import unittest

import rospy
import rostest
import yaml
from rossini_msgs.msg import HumanCommand, Schedule, TaskEvent


def hmi(*args):
    p = subprocess.run(["rosrun", "rossini_cognitive", "hmi", *args, "--timeout", "10"], capture_output=True, text=True)
    return p.returncode, (p.stdout + p.stderr).strip()


class Hmi(unittest.TestCase):
    def setUp(self):
        self.schedule = None
        self.finished = None
        rospy.Subscriber("/cognitive/schedule", Schedule, lambda s: setattr(self, "schedule", s))
        self.refusals = []
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event)

    def on_event(self, e):
        if e.event == TaskEvent.JOB_FINISHED:
            self.finished = e
        elif e.event == TaskEvent.REFUSED:
            self.refusals.append(e.detail)

    def wait(self, what, timeout=30.0):
        deadline = time.time() + timeout
        while getattr(self, what) is None and time.time() < deadline:
            time.sleep(0.05)
        self.assertIsNotNone(getattr(self, what), "no %s within %.0f s" % (what, timeout))

    def test_commands(self):
        self.wait("schedule")
        human = [t for level in self.schedule.levels for t in level.human_tasks]
        weight = [t for t in human if t in ("5", "6")]
        self.assertEqual(len(weight), 1, "the human should have exactly one weight task: %s" % human)
        rc, out = hmi("delegate", weight[0])
        self.assertEqual(rc, 0, out)
        self.assertIn("accepted", out)
        rc, out = hmi("delegate", "42")
        self.assertEqual(rc, 1, out)
        self.assertIn("unknown task '42'", out)
        rc, out = hmi("reassign", "8")
        self.assertEqual(rc, 1, out)
        self.assertIn("not in the robot's schedule", out)
        rc, out = hmi("delegate", "7")
        self.assertEqual(rc, 1, out)
        self.assertIn("robot cannot execute", out)
        # A flood: 50 commands in a quarter of a second. The scheduler takes at most 5 per wall second (its
        # default) and refuses the rest with a reason; the job goes on. (Its subscriber queue may drop a few.)
        flood = rospy.Publisher("/cognitive/human_command", HumanCommand, queue_size=100)
        deadline = time.time() + 5.0
        while flood.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        before = len(self.refusals)
        for _ in range(50):
            flood.publish(HumanCommand(command=HumanCommand.DELEGATE, task_id="42"))
            time.sleep(0.005)
        deadline = time.time() + 10.0
        while len(self.refusals) - before < 50 and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        got = self.refusals[before:]
        self.assertGreaterEqual(len(got), 40, "the flood's commands are answered: %d" % len(got))
        limited = [d for d in got if d.startswith("rate limit")]
        self.assertGreaterEqual(len(limited), len(got) - 5, "at most 5 commands pass the rate limit: %s" % got[:8])
        self.assertTrue(all(d.startswith("rate limit") or "unknown task '42'" in d for d in got), got)
        self.wait("finished", timeout=75.0)
        self.assertTrue(self.finished.detail.startswith("completed"), self.finished.detail)
        record_path = dict(kv.split("=", 1) for kv in self.finished.detail.split()[1:])["record"]
        with open(record_path) as f:
            record = yaml.safe_load(f)
        by = {str(e["task"]): e["agent"] for e in record["executed"] if e["success"] and e["task"] != "home"}
        self.assertEqual(by[weight[0]], "robot")
        self.assertEqual(len(by), 9)


if __name__ == "__main__":
    rospy.init_node("check_hmi")
    rostest.rosrun("rossini_cognitive", "check_hmi", Hmi, sys.argv)
