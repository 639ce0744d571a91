#!/usr/bin/python3
"""Checker of rs4_sim.test (sim time throughout; waits on conditions with wall-clock deadlines only as a
guard against hangs).

1. Once the background is learned and the human works at the bench (sim time >= 7 s), /rs4/separation is
   valid with a plausible d_min: at least 100 human voxels, d_min within [0.1, 1.0] m, the closest human point
   on the operator's side of the bench (y < 0.1), n_RH a unit vector, the latched /rs4/stop false at least
   once; over the next 2 s of sim time at least 40 messages (24 Hz cameras), 90 % of them plausible.
2. The loader of one camera nodelet is killed (the manager unloads the camera): a Separation with stop = true,
   valid = false and a reason naming the camera arrives within the watchdog time plus 0.5 s of sim time (the
   margin covers the unload of the nodelet, which may still publish a frame, and the 4 watchdog checks per
   watchdog period).
"""
import math
import sys
import threading
import time
import unittest

import rosnode
import rospy
import rostest
from rossini_msgs.msg import Separation
from std_msgs.msg import Bool


class CheckRs4Sim(unittest.TestCase):
    def setUp(self):
        rospy.init_node("check_rs4_sim", anonymous=True)
        self.lock = threading.Lock()
        self.msgs = []
        self.stops = []
        rospy.Subscriber("/rs4/separation", Separation, self.on_separation, queue_size=200)
        rospy.Subscriber("/rs4/stop", Bool, lambda m: self.stops.append(m.data), queue_size=10)

    def on_separation(self, msg):
        with self.lock:
            self.msgs.append((rospy.get_time(), msg))

    def wait_for(self, predicate, wall_timeout, since=0.0):
        deadline = time.time() + wall_timeout
        seen = 0
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                fresh = self.msgs[seen:]
                seen = len(self.msgs)
            for t, m in fresh:
                if t >= since and predicate(m):
                    return t, m
            time.sleep(0.02)
        return None

    def test_separation_and_watchdog(self):
        def plausible(m):
            return (m.valid and not m.stop and m.human_voxels >= 100 and math.isfinite(m.min_distance)
                    and 0.1 <= m.min_distance <= 1.0 and m.closest_human_point.y < 0.1)

        # The human stands outside for 4 s, walks 2.05 m at 1.2 m/s and works at area 1 from about 6 s on.
        work_start = rospy.get_param("~work_start", 7.0)
        got = self.wait_for(plausible, 150.0, since=work_start)
        with self.lock:
            tail = [(round(t, 2), m.valid, m.stop, m.human_voxels, round(m.min_distance, 3), m.reason[:120])
                    for t, m in self.msgs[-5:]]
        self.assertIsNotNone(got, "no valid Separation with a plausible d_min; last messages: %s" % tail)
        t_ok, m = got
        n = math.sqrt(m.direction.x ** 2 + m.direction.y ** 2 + m.direction.z ** 2)
        self.assertAlmostEqual(n, 1.0, places=3)
        self.assertGreaterEqual(m.max_robot_speed, 0.0)
        self.assertTrue(0.0 <= m.delta_s <= 1.0)
        # per link: the arm's links by name, each with its own closest human voxel; the nearest link's distance is
        # not farther than d_min by more than one voxel diagonal (d_min joins voxel centres, the links' entries
        # reach the padded capsules)
        names = [l.link for l in m.links]
        self.assertIn("wrist_3_link", names, names)
        finite = [l.distance for l in m.links if math.isfinite(l.distance)]
        self.assertTrue(finite, "no link has a human voxel")
        self.assertLessEqual(min(finite), m.min_distance + math.sqrt(3) * 0.05 + 1e-6)
        self.assertIn(False, self.stops, "the latched stop was never released")
        rospy.loginfo("valid at sim %.2f s: d_min %.3f m, %d human voxels, %d robot voxels, %d occluded",
                      t_ok, m.min_distance, m.human_voxels, m.robot_voxels, m.occluded_voxels)

        # For the next 2 s of sim time while the human works: Separation at the camera rate (24 Hz, >= 40 in
        # 2 s), at least 90 % of them valid with a plausible d_min.
        window = 2.0
        t_end = t_ok + window
        deadline = time.time() + 60.0
        while rospy.get_time() < t_end + 0.1 and time.time() < deadline:
            time.sleep(0.05)
        with self.lock:
            in_window = [m for t, m in self.msgs if t_ok < t <= t_end]
        good = [m for m in in_window if plausible(m)]
        dists = sorted(m.min_distance for m in good)
        rospy.loginfo("window: %d messages, %d plausible, d_min median %.3f m", len(in_window), len(good),
                      dists[len(dists) // 2] if dists else float("nan"))
        self.assertGreaterEqual(len(in_window), 40)
        self.assertGreaterEqual(len(good), 0.9 * len(in_window),
                                [(m.valid, m.stop, m.human_voxels, round(m.min_distance, 3), m.reason[:80])
                                 for m in in_window if not plausible(m)][:5])

        camera = rospy.get_param("~camera_to_kill")
        watchdog = rospy.get_param("~watchdog_time")
        t_kill = rospy.get_time()
        rosnode.kill_nodes(["/" + camera])
        got = self.wait_for(lambda s: s.stop and not s.valid and camera in s.reason, 60.0, since=t_kill)
        self.assertIsNotNone(got, "no fail-safe Separation naming %s after killing it" % camera)
        t_stop, s = got
        rospy.loginfo("stop %.3f s (sim) after killing %s: %s", t_stop - t_kill, camera, s.reason)
        self.assertLessEqual(t_stop - t_kill, watchdog + 0.5, s.reason)
        self.assertEqual(s.delta_s, 0.0)
        self.assertTrue(self.stops and self.stops[-1], "the latched stop is not true")


if __name__ == "__main__":
    rostest.rosrun("rossini_rs4", "rs4_sim", CheckRs4Sim, sys.argv)
