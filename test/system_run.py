"""One run of a system launch for the checkers of this directory (check_lab.py, check_flexible.py, ...), through
rossini_bringup/scripts/launch_runner.py: a roslaunch of its own on its own loopback port, its log in OUT/launch.log and its
status in OUT/status.json; the assertions on a run's ground-truth tally; and the run and the common assertions of
a use case without rescheduling (check_schindler.py, check_whirlpool.py). Importing it also puts the checkers'
other modules on sys.path: rossini_bringup/scripts (task_stop, alpha_distance, replay_summary, workshift_checks) and
rossini_cognitive/test (check_job_run)."""
import csv
import json
import os
import subprocess
import sys
import time

import rospkg
import rospy
import yaml

for _path in (os.path.join(rospkg.RosPack().get_path("rossini_bringup"), "scripts"),
              os.path.join(rospkg.RosPack().get_path("rossini_cognitive"), "test")):
    if _path not in sys.path:
        sys.path.insert(0, _path)


def read_suite_params(test, default_port, default_timeout, launch_param="~launch"):
    """Puts the private parameters every system checker reads on `test`: launch (`launch_param`), runner, out,
    rtf (~real_time_factor, default 1), timeout [wall s], port, and runs = 0 (the port offset of the next run)."""
    test.launch = rospy.get_param(launch_param)
    test.runner = rospy.get_param("~runner")
    test.out = rospy.get_param("~out")
    test.rtf = float(rospy.get_param("~real_time_factor", 1.0))
    test.timeout = float(rospy.get_param("~timeout", default_timeout))
    test.port = int(rospy.get_param("~port", default_port))
    test.runs = 0


def run_launch(runner, launch, out, port, timeout, expect_exit, launch_args, outputs=(), ignore_death=()):
    """Runs `launch` with `launch_args` (name:=value strings) until the node `expect_exit` exits (or `timeout`
    wall seconds). Files named in `outputs` are removed from `out` first, so that a stale one is never read; the
    deaths of the nodes named in `ignore_death` (killed on purpose) are not failures.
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
                     "--label", os.path.basename(out)] + (["--ignore-death", ",".join(ignore_death)] if ignore_death else [])
                    + [launch] + list(launch_args))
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


def assert_safe_run(test, out, name, recorder, checker):
    """The safety invariant of a composed run: no ISO/TS 15066 row exceeded and no cycle that used an RS4 stop
    moving the robot (run_recorder's recorder.json), and the ground-truth tally (assert_ground_truth)."""
    test.assertEqual(recorder["iso_row_violations"], 0, "%s: commanded speed toward the human above v_max" % name)
    test.assertEqual(recorder["rs4_stop_violations"], 0, "%s: a cycle that used an RS4 stop moved the robot" % name)
    assert_ground_truth(test, out, name, recorder["control_cycles"], checker)


def run_fixed_allocation_use_case(test, name, default_port, default_timeout):
    """One run of rossini_bringup/launch/<name>.launch with the checker's private parameters (~launch, ~runner, ~job, ~out,
    ~real_time_factor, ~timeout [wall s], ~port), no snapshots, until the scheduler exits. Asserts that the job
    finished, that no process died, and that every task was done once with its precedences kept (check_record; the
    checker has put rossini_cognitive/test on sys.path). Returns (out, record, done, recorder, wall): the run
    directory, the run record, check_record's tasks, run_recorder's recorder.json and the wall time [s]."""
    from check_job_run import check_record
    read_suite_params(test, default_port, default_timeout)
    out = test.out
    with open(rospy.get_param("~job")) as f:
        job = yaml.safe_load(f)
    t0 = time.time()
    args = ["out:=" + out, "real_time_factor:=%s" % test.rtf, "snapshots:=false"]
    ended, died = run_launch(test.runner, test.launch, out, test.port, test.timeout, "scheduler", args)
    records = [f for f in os.listdir(out) if f.startswith(name + "_") and f.endswith(".yaml")]
    test.assertTrue(ended != "timeout" and records,
                    "the job did not finish within %.0f s wall; see %s/launch.log" % (test.timeout, out))
    test.assertEqual(died, [], "processes died; see %s/launch.log" % out)
    with open(os.path.join(out, records[0])) as f:
        record = yaml.safe_load(f)
    done = check_record(test, record, job)
    with open(os.path.join(out, "recorder.json")) as f:
        recorder = json.load(f)
    return out, record, done, recorder, time.time() - t0


def assert_fixed_allocation(test, name, out, done, recorder, schedule, control_period, min_cycles):
    """The assertions every use case without rescheduling (`name`, as in run_fixed_allocation_use_case) shares: the
    thesis' `schedule` ({agent: [task ids]}), no reassignment, at least `min_cycles` control cycles at a median period within 10 % of `control_period` [s] (the
    arm's T_r), RS4 in the loop (valid in > 80 % of its frames, its rows in some cycle), and assert_safe_run."""
    for agent, tasks in schedule.items():
        for t in tasks:
            test.assertEqual(done[t]["agent"], agent, "T%s should be done by the %s (thesis 4.3.3)" % (t, agent))
    with open(os.path.join(out, "events.csv")) as f:
        reassigned = [row for row in csv.DictReader(f) if row["event"] == "reassigned"]
    test.assertEqual(reassigned, [], "no rescheduling in this use case")
    test.assertGreater(recorder["control_cycles"], min_cycles, "the execution layer hardly ran")
    period = recorder["control_period"]["median_s"]
    test.assertLess(abs(period - control_period), 0.1 * control_period,
                    "the execution layer's cycles were %.4f s apart (median), not T_r = %.0f ms" % (
                        period, 1e3 * control_period))
    test.assertGreater(recorder["separation_valid_frames"], 0.8 * recorder["separation_frames"],
                       "RS4 was invalid in more than 20 % of its frames")
    test.assertGreater(recorder["rs4_row_cycles"], 0, "no control cycle had an RS4 row")
    assert_safe_run(test, out, name, recorder, "check_" + name)
