#!/usr/bin/python3
"""rostest checker of pose_array_skeleton (pose_array_skeleton.test).

Publishes PoseArrays of three joints (pelvis still, l_wrist still, r_wrist at 0.5 m/s along x) on /mocap/operator at
50 Hz and checks the HumanSkeleton on /sim/human/skeleton: the names of ~joint_names, the positions, and the
finite-difference velocity of the moving wrist (within 1e-6 m/s: the stamps are exact). Then samples in another frame,
with two entries, and with a NaN: none of them is published while 20 are sent; samples in `world` are again.
"""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Pose, PoseArray
from rossini_msgs.msg import HumanSkeleton

NAMES = ["pelvis", "l_wrist", "r_wrist"]
RATE = 50.0  # [Hz]
SPEED = 0.5  # [m/s] of r_wrist along x


class PoseArraySkeleton(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.received = []
        self.sub = rospy.Subscriber("/sim/human/skeleton", HumanSkeleton, self.on_skeleton, queue_size=100)
        self.pub = rospy.Publisher("/mocap/operator", PoseArray, queue_size=100)
        deadline = rospy.get_time() + 20.0
        while (self.pub.get_num_connections() == 0 or self.sub.get_num_connections() == 0) and \
                rospy.get_time() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(self.pub.get_num_connections(), 0, "pose_array_skeleton does not subscribe")
        self.k = 0
        self.t0 = rospy.Time.now()

    def on_skeleton(self, msg):
        with self.lock:
            self.received.append(msg)

    def count(self):
        with self.lock:
            return len(self.received)

    def send(self, n, frame="world", entries=3, nan=False):
        rate = rospy.Rate(RATE)
        for _ in range(n):
            msg = PoseArray()
            msg.header.frame_id = frame
            msg.header.stamp = self.t0 + rospy.Duration(self.k / RATE)
            for j in range(entries):
                p = Pose()
                p.orientation.w = 1.0
                p.position.y = 0.2 * j
                p.position.z = 1.0
                if j == 2:
                    p.position.x = SPEED * self.k / RATE
                    if nan:
                        p.position.x = float("nan")
                msg.poses.append(p)
            self.k += 1
            self.pub.publish(msg)
            rate.sleep()

    def wait_for(self, n, timeout=5.0):
        deadline = rospy.get_time() + timeout
        while self.count() < n and rospy.get_time() < deadline:
            rospy.sleep(0.01)
        return self.count() >= n

    def test_conversion_and_refusals(self):
        self.send(10)
        self.assertTrue(self.wait_for(10), "got %d of 10 skeletons" % self.count())
        with self.lock:
            last = self.received[-1]
        self.assertEqual(list(last.names), NAMES)
        self.assertEqual(last.header.frame_id, "world")
        self.assertAlmostEqual(last.positions[2].x, SPEED * 9 / RATE, places=9)
        self.assertEqual(len(last.velocities), 3)
        self.assertAlmostEqual(last.velocities[2].x, SPEED, delta=1e-6)
        self.assertAlmostEqual(last.velocities[0].x, 0.0, delta=1e-9)

        before = self.count()
        self.send(20, frame="mocap")
        self.send(20, entries=2)
        self.send(20, nan=True)
        # A good sample after the bad ones: the node handles and publishes in order, so once it arrives any bad one
        # that had been published would have arrived before it.
        self.send(1)
        self.assertTrue(self.wait_for(before + 1), "a good sample after the refused ones was not published")
        self.assertEqual(self.count(), before + 1, "a refused sample was published")
        with self.lock:
            last = self.received[-1]
        self.assertFalse(any(math.isnan(p.x) for p in last.positions))


if __name__ == "__main__":
    rospy.init_node("check_pose_array_skeleton")
    rostest.rosrun("rossini_perception", "pose_array_skeleton", PoseArraySkeleton)
