"""One run of a system launch for the checkers of this directory (check_lab.py, check_flexible.py), through
tools/launch_runner.py: a roslaunch of its own on its own loopback port, its log in OUT/launch.log and its
status in OUT/status.json; and the assertions on a run's ground-truth tally."""
import json
import os
import subprocess

import rospy


def run_launch(runner, launch, out, port, timeout, expect_exit, launch_args, outputs=()):
    """Runs `launch` with `launch_args` (name:=value strings) until the node `expect_exit` exits (or `timeout`
    wall seconds). Files named in `outputs` are removed from `out` first, so that a stale one is never read.
    Returns (ended, failed): how the run ended ("exit", "timeout", ... or None without a status) and the
    processes that died other than the expected exit."""
    os.makedirs(out, exist_ok=True)
    status = os.path.join(out, "status.json")
    for name in ("status.json",) + tuple(outputs):
        path = os.path.join(out, name)
        if os.path.exists(path):
            os.remove(path)
    subprocess.call(["/usr/bin/python3", runner, "--port", str(port), "--log", os.path.join(out, "launch.log"),
                     "--timeout", str(timeout), "--status", status, "--expect-exit", expect_exit,
                     "--label", os.path.basename(out), launch] + list(launch_args))
    if not os.path.exists(status):
        return None, ["runner wrote no status"]
    with open(status) as f:
        st = json.load(f)
    return st["ended"], st["failed"]


def assert_ground_truth(test, out, name, control_cycles, checker):
    """Asserts the run's ground_truth_monitor tally (OUT/ground_truth.json): more than 90 % of `control_cycles`
    checked, 0 violations, 0 contacts; logs it as `checker: name: ...`."""
    with open(os.path.join(out, "ground_truth.json")) as f:
        truth = json.load(f)
    rospy.loginfo("%s: %s: against the true human: %d cycles (%d unchecked), %d moving, %d rows, %d violations, "
                  "%d contacts, max ratio %.3f, min true distance %s m", checker, name, truth["cycles"],
                  truth["unchecked_cycles"], truth["moving_cycles"], truth["rows"], truth["violations"],
                  truth["contacts"], truth["max_ratio"], truth["min_distance_m"])
    test.assertGreater(truth["cycles"], 0.9 * control_cycles, "%s: the ground-truth check saw too few control cycles" % name)
    test.assertEqual(truth["violations"], 0, "%s: too fast toward the true human: %s" % (name, truth["first_violations"]))
    test.assertEqual(truth["contacts"], 0, "%s: the moving robot touched the true human: %s" % (name, truth["first_violations"]))
