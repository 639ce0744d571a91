#!/usr/bin/python3
"""rostest checker of test/replay.test: records a bag of the lab cell's RS4 inputs (rs4.launch bag:=..., ~duration s
of sim time, two 320 x 240 cameras, the operator walking in after RS4 has learned the empty cell), plays it into
replay.launch and compares the replayed RS4 with the recorded one (rossini_bringup/scripts/replay_summary.py pairs the frames by
stamp). It asserts:
  - the recording: at least MIN_FRAME_SHARE of the frames two cameras give at 24 Hz, RS4 valid in most, and the
    operator seen in at least MIN_HUMAN_FRAMES (the premise);
  - the replay: a partner for MIN_MATCHED of the live frames; valid where the live RS4 was valid in MIN_VALID of them
    (it learns the background from the bag's first frames); the operator seen in MIN_HUMAN of the frames in which
    the live RS4 saw him; d_min within MAX_MEDIAN_DIFF_M of the live one at the median and MAX_P95_DIFF_M at the p95
    (the same clouds: the difference is zero unless a frame fuses another pair of clouds);
  - perception's shells ran on the replayed skeleton (valid, with capsules, in most of its messages).
The clouds bag (about 45 MB per second of sim time) is removed after a passing run.

Parameters (private): ~record_launch, ~launch (replay.launch), ~runner, ~out, ~duration [s], ~timeout (wall s), ~port.
"""
import json
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import read_suite_params, run_launch  # noqa: E402
import replay_summary  # noqa: E402  (rossini_bringup/scripts, on sys.path through system_run)

MIN_FRAME_SHARE = 0.8
MIN_HUMAN_FRAMES = 24  # one second of frames
MIN_MATCHED = 0.95
MIN_VALID = 0.95
MIN_HUMAN = 0.95
MAX_MEDIAN_DIFF_M = 0.02
MAX_P95_DIFF_M = 0.05


class Replay(unittest.TestCase):
    def test_replayed_rs4_matches_the_recording(self):
        read_suite_params(self, 11600, 120.0)
        duration = float(rospy.get_param("~duration", 8.0))
        clouds = os.path.join(self.out, "clouds.bag")
        replayed = os.path.join(self.out, "replay.bag")
        for f in (clouds, replayed):
            if os.path.exists(f):
                os.remove(f)
        _, died = run_launch(self.runner, rospy.get_param("~record_launch"), os.path.join(self.out, "record"),
                             self.port, self.timeout, "rosbag_record",
                             ["bag:=" + clouds, "bag_duration:=%g" % duration, "snapshots:=false",
                              "out:=" + os.path.join(self.out, "record")])
        self.assertEqual(died, [], "recording: processes died; see %s/record/launch.log" % self.out)
        self.assertTrue(os.path.exists(clouds), "no bag recorded; see %s/record/launch.log" % self.out)
        _, died = run_launch(self.runner, self.launch, os.path.join(self.out, "play"), self.port + 1, self.timeout,
                             "rosbag_play", ["bag:=" + clouds, "out_bag:=" + replayed])
        self.assertEqual(died, [], "replay: processes died; see %s/play/launch.log" % self.out)
        s = replay_summary.summarize(replayed)
        rospy.loginfo("check_replay: %s", json.dumps(s, sort_keys=True))
        with open(os.path.join(self.out, "summary.json"), "w") as f:
            json.dump(s, f, indent=1, sort_keys=True)

        self.assertGreaterEqual(s["live_frames"], MIN_FRAME_SHARE * 24.0 * duration, "the recording has few RS4 frames")
        self.assertGreaterEqual(s["live_human_frames"], MIN_HUMAN_FRAMES, "the operator was hardly seen live")
        self.assertGreaterEqual(s["matched"], MIN_MATCHED * s["live_frames"], "replayed frames missing")
        self.assertGreaterEqual(s["replay_valid_of_live_valid"], MIN_VALID, "the replayed RS4 was invalid")
        self.assertGreaterEqual(s["human_agreement"], MIN_HUMAN, "the replayed RS4 missed the operator")
        self.assertLessEqual(s["d_min_abs_diff_median_m"], MAX_MEDIAN_DIFF_M)
        self.assertLessEqual(s["d_min_abs_diff_p95_m"], MAX_P95_DIFF_M)
        self.assertGreater(s["shells_valid_with_human"], 0.9 * s["shells_frames"], "no shells on the replay")
        os.remove(clouds)


if __name__ == "__main__":
    rospy.init_node("check_replay")
    rostest.rosrun("rossini_system", "check_replay", Replay)
