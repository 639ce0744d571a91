#!/usr/bin/python3
"""The heaviest steps of the last build, from ninja's log (.ws/build/.ninja_log): wall time per translation
unit or link step, as ninja measured it (with -j2 two run at once, so the sum exceeds the build's wall time).

Usage: tools/build_profile.py [BUILD_DIR] [--top N]   (default .ws/build, 10)
Only the latest run of each output counts: after an incremental build, steps that were not re-run keep the
time of their last run.
"""
import argparse
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", ".ws", "build"))
    ap.add_argument("--top", type=int, default=10)
    args = ap.parse_args()
    log = os.path.join(args.build_dir, ".ninja_log")
    if not os.path.exists(log):
        sys.exit("build_profile: %s not found: build first (./rossini build)" % log)
    latest = {}
    with open(log) as f:
        for line in f:
            if line.startswith("#"):
                continue
            parts = line.rstrip("\n").split("\t")
            if len(parts) < 4:
                continue
            start, end, output = int(parts[0]), int(parts[1]), parts[3]
            latest[output] = (end - start) / 1000.0
    steps = sorted(((t, o) for o, t in latest.items() if o.endswith((".o", ".so", ".a")) or "/devel/lib/" in o),
                   reverse=True)
    total = sum(t for t, _ in steps)
    print("%d steps, %.0f s of step time in all" % (len(steps), total))
    print("%8s  %s" % ("wall [s]", "output"))
    for t, o in steps[:args.top]:
        print("%8.1f  %s" % (t, o.replace("/CMakeFiles/", " : ").replace(".dir/", "/")))


if __name__ == "__main__":
    main()
