#!/usr/bin/python3
"""rostest checker of the perception nodes on synthetic inputs (perception_inputs.test).

Publishes a standing human skeleton (human.yaml's neutral pose in front of the lab bench) at 100 Hz of sim
time, an RS4-like human voxel cloud (the true body offset by 3 cm from the tracked one, plus a cluster
0.6 m away), the lab arm's joint state and the simulator's object observations, and checks:
- human shells valid and containing every voxel (fusion), one extra capsule for the far cluster;
- a frozen tracker (the same joints re-stamped): shells valid=false with a 'frozen' reason within 3 samples,
  valid again when the joints move;
- a skeleton in another frame: refused, shells valid=false naming the frame, valid again in `world`;
- once the skeleton stops: shells valid=false with a 'stale' reason, every voxel inside the envelope,
  and HumanState valid=false (areas: the last known, here none);
- robot shells for every link capsule of the arm, ids 'arm/<link>';
- the scene map reports shape_circle moved (5 cm), usb_key_1 missing and weight_1 damaged, ok otherwise.
"""
import math
import random
import struct
import threading
import time
import unittest

import rospy
import rostest
import yaml
from geometry_msgs.msg import Point, Vector3
from rossini_msgs.msg import CapsuleArray, HumanSkeleton, HumanState, SceneObject, SceneObjects
from sensor_msgs.msg import JointState, PointCloud2, PointField
from std_msgs.msg import Header, String


def seg_dist(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    n = sum(x * x for x in ab)
    t = 0.0 if n < 1e-12 else max(0.0, min(1.0, sum(ab[i] * ap[i] for i in range(3)) / n))
    return math.sqrt(sum((a[i] + t * ab[i] - p[i]) ** 2 for i in range(3)))


NOISE = 0.0001  # [m] the live tracker's noise per coordinate (a frozen one repeats its joints exactly)


def contains(msg, points, tolerance=5 * NOISE):
    # The voxels enlarge the limbs of the skeleton they were fused with; a later, noisy skeleton moves the limbs
    # by a few NOISE, hence the tolerance.
    caps = [((c.a.x, c.a.y, c.a.z), (c.b.x, c.b.y, c.b.z), c.radius) for c in msg.capsules]
    return [p for p in points if not any(seg_dist(p, a, b) <= r + tolerance for a, b, r in caps)]


class SyntheticInputs(unittest.TestCase):
    def setUp(self):
        with open(rospy.get_param("~human_model")) as f:
            self.model = yaml.safe_load(f)
        with open(rospy.get_param("~cell_file")) as f:
            self.cell = yaml.safe_load(f)
        self.human, self.robot, self.state, self.scene = None, None, None, None
        self.events = []
        rospy.Subscriber("/perception/human_capsules", CapsuleArray, lambda m: setattr(self, "human", m))
        rospy.Subscriber("/perception/robot_capsules", CapsuleArray, lambda m: setattr(self, "robot", m))
        rospy.Subscriber("/perception/human_state", HumanState, lambda m: setattr(self, "state", m))
        rospy.Subscriber("/perception/scene_objects", SceneObjects, lambda m: setattr(self, "scene", m))
        rospy.Subscriber("/scene_map/events", String, lambda m: self.events.append(m.data))
        self.skel_pub = rospy.Publisher("/sim/human/skeleton", HumanSkeleton, queue_size=10)
        self.vox_pub = rospy.Publisher("/rs4/human_voxels", PointCloud2, queue_size=2)
        self.joint_pub = rospy.Publisher("/joint_states", JointState, queue_size=10)
        self.obj_pub = rospy.Publisher("/sim/objects", SceneObjects, queue_size=2)
        self.deadline = time.time() + float(rospy.get_param("~timeout", 30))
        self.skeleton_on = True
        self.frozen = False
        self.skeleton_frame = "world"

    def wait_for(self, what, cond):
        while time.time() < self.deadline and not rospy.is_shutdown():
            if cond():
                return
            time.sleep(0.02)
        self.fail("timed out waiting for " + what)

    def joints(self):
        # neutral pose facing +y (yaw = pi/2: x' = -y, y' = x) at (0, -0.85); the body frame faces +x.
        out = {}
        for name, (x, y, z) in self.model["neutral"].items():
            out[name] = (-y + 0.0, x - 0.85, z)
        return out

    def voxels(self):
        # Voxel centres (5 cm grid) of the true body = tracked skeleton shifted by 3 cm in x, plus a cluster.
        j = {k: (v[0] + 0.03, v[1], v[2]) for k, v in self.joints().items()}
        caps = [(j[c["a"]], j[c["b"]], c["radius"]) for c in self.model["capsules"]]
        caps.append(((0.6, -0.85, 1.0), (0.6, -0.85, 1.1), 0.05))
        v = 0.05
        cells = set()
        for a, b, r in caps:
            lo = [int(math.floor((min(a[i], b[i]) - r - v) / v)) for i in range(3)]
            hi = [int(math.ceil((max(a[i], b[i]) + r + v) / v)) for i in range(3)]
            for ix in range(lo[0], hi[0] + 1):
                for iy in range(lo[1], hi[1] + 1):
                    for iz in range(lo[2], hi[2] + 1):
                        p = ((ix + 0.5) * v, (iy + 0.5) * v, (iz + 0.5) * v)
                        if seg_dist(p, a, b) <= r + v / 2:
                            cells.add((ix, iy, iz))
        pts = [((ix + 0.5) * v, (iy + 0.5) * v, (iz + 0.5) * v) for ix, iy, iz in sorted(cells)]
        return pts

    def cloud(self, pts, stamp):
        m = PointCloud2()
        m.header = Header(stamp=stamp, frame_id="world")
        m.height, m.width = 1, len(pts)
        m.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1) for i, n in enumerate("xyz")]
        m.point_step, m.row_step, m.is_dense = 12, 12 * len(pts), True
        m.data = b"".join(struct.pack("<fff", *p) for p in pts)
        return m

    def publisher_loop(self, pts):
        names = list(self.joints().keys())
        rng = random.Random(7)
        still = [Point(*self.joints()[n]) for n in names]
        rate = rospy.Rate(100)
        k = 0
        while not rospy.is_shutdown() and not self.stop:
            now = rospy.Time.now()
            if self.skeleton_on:
                # a live tracker's noise, or, frozen, the same joints re-stamped
                pos = still if self.frozen else [Point(*(c + rng.gauss(0.0, NOISE) for c in self.joints()[n]))
                                                 for n in names]
                self.skel_pub.publish(HumanSkeleton(header=Header(stamp=now, frame_id=self.skeleton_frame), names=names,
                                                    positions=pos, velocities=[Vector3()] * len(names)))
            if k % 4 == 0:
                self.vox_pub.publish(self.cloud(pts, now))
                self.joint_pub.publish(JointState(header=Header(stamp=now), name=self.arm_joints,
                                                  position=self.arm_home, velocity=[0.0, 0.5, 0, 0, 0, 0]))
            if k % 20 == 0:
                self.obj_pub.publish(self.objects(now))
            k += 1
            rate.sleep()

    def objects(self, stamp):
        out = SceneObjects(header=Header(stamp=stamp, frame_id="world"))
        for o in self.cell["objects"]:
            if o["id"] == "usb_key_1":
                continue
            s = SceneObject(id=o["id"], type=o["type"])
            x, y, z = o["pose"]["xyz"]
            s.pose.position.x = x + (0.05 if o["id"] == "shape_circle" else 0.0)
            s.pose.position.y, s.pose.position.z = y, z
            s.pose.orientation.w = 1.0
            s.status = SceneObject.STATUS_DAMAGED if o["id"] == "weight_1" else SceneObject.STATUS_OK
            out.objects.append(s)
        return out

    def test_all(self):
        self.arm_joints = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                           "wrist_2_joint", "wrist_3_joint"]
        self.arm_home = self.cell["robots"][0]["home"]
        pts = self.voxels()
        self.stop = False
        self.wait_for("/clock", lambda: not rospy.Time.now().is_zero())
        th = threading.Thread(target=self.publisher_loop, args=(pts,))
        th.start()
        try:
            # 1. fused shells
            fused = []

            def fused_shells():
                h = self.human
                if h is not None and h.valid and any(c.id.startswith("voxels_") for c in h.capsules) and \
                        (not fused or fused[-1] is not h):
                    fused.append(h)
                return len(fused) >= 5  # the fifth valid message after the first fusion
            self.wait_for("valid human shells with the voxel cluster", fused_shells)
            h = fused[-1]
            self.assertTrue(h.valid)
            self.assertEqual(h.header.frame_id, "world")
            missed = contains(h, pts)
            self.assertFalse(missed, "%d of %d voxels outside the fused shells" % (len(missed), len(pts)))
            self.assertEqual(len([c for c in h.capsules if c.id.startswith("voxels_")]), 1)
            # 2. robot shells
            self.wait_for("robot shells", lambda: self.robot is not None)
            self.assertTrue(self.robot.valid, self.robot.reason)
            self.assertTrue(self.robot.capsules and all(c.id.startswith("arm/") for c in self.robot.capsules))
            self.assertTrue(any(c.velocity.x ** 2 + c.velocity.y ** 2 + c.velocity.z ** 2 > 0.01 for c in self.robot.capsules))
            # 3. scene map
            self.wait_for("scene map statuses", lambda: self.scene is not None and
                          any(o.status != SceneObject.STATUS_OK for o in self.scene.objects))
            st = {o.id: o.status for o in self.scene.objects}
            self.assertEqual(st["shape_circle"], SceneObject.STATUS_MOVED)
            self.assertEqual(st["usb_key_1"], SceneObject.STATUS_MISSING)
            self.assertEqual(st["weight_1"], SceneObject.STATUS_DAMAGED)
            self.assertEqual(sum(1 for s in st.values() if s != SceneObject.STATUS_OK), 3)
            self.wait_for("scene events", lambda: len(self.events) >= 3)
            # 4. frozen tracker: the third identical sample (frozen_samples 3) makes the shells invalid
            self.wait_for("valid human shells before the freeze", lambda: self.human is not None and self.human.valid)
            self.frozen = True
            self.wait_for("invalid human shells (frozen)",
                          lambda: self.human is not None and not self.human.valid and "frozen" in self.human.reason)
            self.assertIn("skeleton frozen", self.human.reason)
            self.frozen = False
            self.wait_for("valid human shells after the freeze", lambda: self.human is not None and self.human.valid)
            # 5. a skeleton in another frame is refused (not relabelled): the shells go invalid and say why
            self.skeleton_frame = "kinect_link"
            self.wait_for("invalid human shells (frame)",
                          lambda: self.human is not None and not self.human.valid and "kinect_link" in self.human.reason)
            self.assertIn("expected the cell frame 'world'", self.human.reason)
            self.skeleton_frame = "world"
            self.wait_for("valid human shells in world again", lambda: self.human is not None and self.human.valid)
            # 6. stale skeleton
            self.wait_for("valid HumanState", lambda: self.state is not None and self.state.valid)
            self.skeleton_on = False
            self.wait_for("invalid human shells", lambda: self.human is not None and not self.human.valid)
            self.wait_for("envelope", lambda: self.human.capsules and not self.human.valid)
            h = self.human
            self.assertIn("stale", h.reason)
            self.assertTrue(all(c.id.startswith("envelope_") for c in h.capsules))
            missed = contains(h, pts)
            self.assertFalse(missed, "%d voxels outside the stale envelope" % len(missed))
            self.wait_for("invalid HumanState", lambda: not self.state.valid)
            self.assertEqual(self.state.occupied_areas, [])  # hanging wrists, in front of the bench: no area
        finally:
            self.stop = True
            th.join()


if __name__ == "__main__":
    rospy.init_node("check_synthetic_inputs")
    rostest.rosrun("rossini_perception", "perception_inputs", SyntheticInputs)
