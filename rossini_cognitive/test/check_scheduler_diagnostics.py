#!/usr/bin/python3
"""rostest checker of a scheduler's /diagnostics (scheduler_diagnostics.test: scheduler_node; andor_diagnostics.test:
andor_scheduler_node).

1. Without an execution layer the scheduler's status is an ERROR that says its ExecuteTask server is not connected.
2. This checker then starts the fake execution server (rossini_cognitive/fake_execution_server, the execution
   layer's ExecuteTask action): the status becomes OK and names the running job and the tasks of robot and human.
3. It stops the server again: ERROR, naming the missing server.
Each step waits for the condition (30 s wall at most), not for a time.

Parameters (private): ~status (the status name after the node's, "scheduler" or "andor_scheduler"), ~job_name (the
job the OK status names), ~server (the fake server's private parameters, a dict).
"""
import threading
import time
import unittest

import roslaunch
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus


class SchedulerDiagnostics(unittest.TestCase):
    def setUp(self):
        self.status_name = rospy.get_param("~status", "scheduler")
        self.lock = threading.Lock()
        self.status = None
        self.seen = []  # (level, message) of every distinct status, for the failure message
        self.sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=50)

    def on_diagnostics(self, msg):
        for s in msg.status:
            if s.name.endswith(": " + self.status_name):
                with self.lock:
                    self.status = s
                    if not self.seen or self.seen[-1] != (s.level, s.message):
                        self.seen.append((s.level, s.message))

    def wait_for(self, level, text, what):
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                s = self.status
            if s is not None and s.level == level and text in s.message:
                return s
            time.sleep(0.05)
        with self.lock:
            seen = list(self.seen)
        self.fail("%s: the statuses were %s" % (what, seen))

    def test_status_follows_the_execution_layer(self):
        s = self.wait_for(DiagnosticStatus.ERROR, "ExecuteTask action server is not connected",
                          "no error without the execution layer")
        self.assertIn(("execution layer", "not connected"), [(v.key, v.value) for v in s.values])

        for key, value in rospy.get_param("~server", {}).items():
            rospy.set_param("/execution/" + key, value)
        launch = roslaunch.scriptapi.ROSLaunch()
        launch.start()
        server = launch.launch(roslaunch.core.Node("rossini_cognitive", "fake_execution_server", name="execution",
                                                   namespace="/", output="screen"))
        try:
            job = rospy.get_param("~job_name")
            s = self.wait_for(DiagnosticStatus.OK, "job '%s'" % job, "not OK with the execution layer and a job")
            values = dict((v.key, v.value) for v in s.values)
            self.assertEqual(values["execution layer"], "connected")
            self.assertEqual(values["job"], job)
            self.assertIn("robot", s.message)
            self.assertIn("human", s.message)
        finally:
            server.stop()
        self.wait_for(DiagnosticStatus.ERROR, "ExecuteTask action server is not connected",
                      "no error after the execution layer went away")
        launch.stop()


if __name__ == "__main__":
    rospy.init_node("check_scheduler_diagnostics")
    rostest.rosrun("rossini_cognitive", "check_scheduler_diagnostics", SchedulerDiagnostics)
