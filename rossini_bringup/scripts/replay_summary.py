#!/usr/bin/python3
"""RS4 replayed from a bag against RS4 as it ran when the bag was recorded (rossini_bringup/launch/replay.launch's
out_bag: /rs4/separation is the replay's, /recorded/rs4/separation the live one's).

Each live frame is paired with the replayed frame of the same header stamp (RS4 stamps a Separation with its newest
cloud's stamp, and the bag carries those stamps unchanged), or else the nearest one within MATCH_S. Printed (and
returned by summarize()) as JSON:
  live_frames, replay_frames, matched: Separations of each side and the live frames that have a replayed partner;
  live_valid, replay_valid_of_live_valid: live frames with valid = true, and the share of those whose partner is
      valid too (the replay learns its background from the bag's first frames, as the live RS4 did);
  human_agreement: of the matched frames in which both are valid and the live RS4 saw a human, the share in which the
      replay saw one too;
  d_min_abs_diff_median_m / _p95_m: |d_min live - d_min replay| over matched frames both valid with a human;
  shells_frames / shells_valid_with_human: perception's human shells computed on the replayed skeleton, and those
      valid with at least one capsule.
Usage: replay_summary.py OUT_BAG [--json FILE]
"""
import argparse
import bisect
import json
import math
import sys

import rosbag

MATCH_S = 0.021  # [s] half a camera period at 24 Hz


def _read(bag_file):
    live, replay, shells = [], [], []
    with rosbag.Bag(bag_file) as bag:
        for topic, msg, _ in bag.read_messages(
                topics=["/rs4/separation", "/recorded/rs4/separation", "/perception/human_capsules"]):
            {"/rs4/separation": replay, "/recorded/rs4/separation": live}.get(topic, shells).append(msg)
    live.sort(key=lambda m: m.header.stamp.to_sec())
    replay.sort(key=lambda m: m.header.stamp.to_sec())
    return live, replay, shells


def _partner(replay, stamps, t):
    """The replayed Separation stamped t, or the nearest within MATCH_S, or None."""
    i = bisect.bisect_left(stamps, t)
    best = None
    for j in (i - 1, i):
        if 0 <= j < len(stamps) and abs(stamps[j] - t) <= MATCH_S and (
                best is None or abs(stamps[j] - t) < abs(stamps[best] - t)):
            best = j
    return None if best is None else replay[best]


def _quantile(values, q):
    if not values:
        return None
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]


def summarize(bag_file):
    live, replay, shells = _read(bag_file)
    stamps = [m.header.stamp.to_sec() for m in replay]
    matched = valid_both = live_valid = human_live = human_both = 0
    diffs = []
    for m in live:
        p = _partner(replay, stamps, m.header.stamp.to_sec())
        live_valid += m.valid
        if p is None:
            continue
        matched += 1
        if not (m.valid and p.valid):
            continue
        valid_both += 1
        if m.human_voxels > 0 and math.isfinite(m.min_distance):
            human_live += 1
            if p.human_voxels > 0 and math.isfinite(p.min_distance):
                human_both += 1
                diffs.append(abs(m.min_distance - p.min_distance))
    return {
        "live_frames": len(live),
        "replay_frames": len(replay),
        "matched": matched,
        "live_valid": live_valid,
        "replay_valid_of_live_valid": valid_both / live_valid if live_valid else None,
        "live_human_frames": human_live,
        "human_agreement": human_both / human_live if human_live else None,
        "d_min_abs_diff_median_m": _quantile(diffs, 0.5),
        "d_min_abs_diff_p95_m": _quantile(diffs, 0.95),
        "shells_frames": len(shells),
        "shells_valid_with_human": sum(1 for m in shells if m.valid and m.capsules),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", help="replay.launch's out_bag")
    ap.add_argument("--json", help="also write the summary here")
    a = ap.parse_args()
    s = summarize(a.bag)
    text = json.dumps(s, indent=1, sort_keys=True)
    print(text)
    if a.json:
        with open(a.json, "w") as f:
            f.write(text + "\n")
    return 0 if s["matched"] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
