"""One run of a system launch for the checkers of this directory (check_lab.py, check_flexible.py), through
tools/launch_runner.py: a roslaunch of its own on its own loopback port, its log in OUT/launch.log and its
status in OUT/status.json."""
import json
import os
import subprocess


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
