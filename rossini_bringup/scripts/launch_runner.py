#!/usr/bin/python3
"""One roslaunch on a loopback port of its own, watched until it ends: used by ./rossini demo and by the system
checkers of test/lab.test and test/flexible.test (issue 19, item 5).

    launch_runner.py --port P --log FILE [--until FILE] [--timeout S] [--progress FILE] [--label TEXT]
                     [--cpu FILE] [--expect-exit NODE,...] [--ignore-death NODE,...] [--status FILE]
                     [--ip ADDRESS] [--master URI] LAUNCH_FILE [arg:=value ...]

The launch runs in this process through the roslaunch API (a master of its own on 127.0.0.1:P; refused if the
port is taken), its output goes to --log. On a host of a launch split over two (issue 20 item 9): --ip is the
address this host's nodes give (ROS_IP; the master's too, at ADDRESS:P); --master URI joins the master of the other
host instead of starting one (waiting up to 60 s wall for it). It ends when roslaunch shuts down (a required node ended), when the
file --until exists, at --timeout wall seconds, or on SIGINT/SIGTERM. Processes that die are reported by
roslaunch's process monitor (typed: name and exit code), not found in the log. While it runs, every 5 s:
  --progress FILE  a JSON object written by the launch (e.g. run_recorder.py) is printed as "key value | ...";
  --cpu FILE       the CPU seconds of the launch's processes (`ps` of its process tree) are written as JSON.
At the end --status FILE gets {"ended": "shutdown"|"until"|"timeout"|"signal", "wall_s", "died": [{name,
exit_code}], "failed": [...]}: a death counts as a failure unless the node is an --expect-exit node that
exited 0, or an --ignore-death node. Exit code: 0, 2 for bad arguments or a taken port, 3 if some node failed,
4 on timeout.
"""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import time


def port_taken(ip, port):
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.settimeout(0.5)
        return s.connect_ex((ip, port)) == 0


def wait_for_master(timeout):
    """True once the master of ROS_MASTER_URI answers (within `timeout` wall seconds)."""
    import rosgraph
    deadline = time.time() + timeout
    while time.time() < deadline:
        if rosgraph.Master("/launch_runner").is_online():
            return True
        time.sleep(0.2)
    return False


def process_cpu(root_pid):
    """{executable (or 'nodelet <name>'): CPU seconds} of root_pid's descendants."""
    try:
        out = subprocess.run(["ps", "-eo", "pid=,ppid=,times=,args="], capture_output=True, text=True, timeout=5).stdout
    except (OSError, subprocess.TimeoutExpired):
        return {}
    rows = [line.split(None, 3) for line in out.splitlines()]
    children = {}
    for r in rows:
        if len(r) == 4:
            children.setdefault(int(r[1]), []).append(r)
    cpu, stack = {}, [root_pid]
    while stack:
        for pid, _, secs, args in children.get(stack.pop(), []):
            stack.append(int(pid))
            words = args.split()
            exe = words[0].split("/")[-1]
            if exe.startswith("python") and len(words) > 1:
                exe = words[1].split("/")[-1]
            if exe == "nodelet":
                exe = "nodelet " + next((a.split(":=")[1] for a in words if a.startswith("__name:=")), "?")
            if exe != "ps":  # this sampling itself
                cpu[exe] = cpu.get(exe, 0) + int(secs)
    return cpu


def progress_line(path):
    try:
        with open(path) as f:
            p = json.load(f)
    except (OSError, ValueError):
        return None
    return " | ".join("%s %s" % (k.replace("_", " "), v) for k, v in p.items())


def write_json(path, value):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(value, f, indent=1)
    os.replace(tmp, path)


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--until")
    ap.add_argument("--timeout", type=float, default=3600.0)
    ap.add_argument("--progress")
    ap.add_argument("--label", default="launch")
    ap.add_argument("--cpu")
    ap.add_argument("--expect-exit", default="", help="comma-separated node names that may end with exit code 0")
    ap.add_argument("--ignore-death", default="", help="comma-separated node names whose death is not a failure")
    ap.add_argument("--status")
    ap.add_argument("--ip", default="127.0.0.1", help="ROS_IP of this launch's nodes (and of its master)")
    ap.add_argument("--master", help="join this master (http://host:port) instead of starting one")
    ap.add_argument("launch")
    ap.add_argument("args", nargs="*")
    a = ap.parse_args()
    a.expect_exit = {n for n in a.expect_exit.split(",") if n}
    a.ignore_death = {n for n in a.ignore_death.split(",") if n}
    return a


def watch(a, say):
    """Runs the launch until it ends; returns (how it ended, wall seconds, the processes that died)."""
    import roslaunch.parent  # after the environment is set
    import roslaunch.pmon
    import roslaunch.rlutil

    died = []

    class Deaths(roslaunch.pmon.ProcessListener):
        def process_died(self, name, exit_code):
            died.append({"name": name, "exit_code": exit_code})

    stop = {"signal": False}

    def on_signal(*_):
        stop["signal"] = True

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
    parent = roslaunch.parent.ROSLaunchParent(uuid, [(a.launch, a.args)], port=None if a.master else a.port, process_listeners=[Deaths()],
                                              show_summary=False)
    t0 = time.time()
    ended = "shutdown"
    try:
        parent.start()
        last_report = 0.0
        while not parent.pm.is_shutdown:
            parent.spin_once()
            now = time.time()
            if stop["signal"]:
                ended = "signal"
            elif a.until and os.path.exists(a.until):
                ended = "until"
            elif now - t0 > a.timeout:
                ended = "timeout"
            if ended != "shutdown":
                break
            if now - last_report >= 5.0:
                last_report = now
                report_progress(a, say, now - t0)
            time.sleep(0.2)
    finally:
        parent.shutdown()
    return ended, time.time() - t0, died


def report_progress(a, say, wall):
    if a.progress:
        line = progress_line(a.progress)
        if line:
            say.write("[rossini] %s: %s (%d s wall)\n" % (a.label, line, wall))
    if a.cpu:
        write_json(a.cpu, process_cpu(os.getpid()))


def failed(a, death):
    name = death["name"].rsplit("-", 1)[0]  # roslaunch's process name: <node name>-<counter>
    if name in a.ignore_death:
        return False
    return not (death["exit_code"] == 0 and name in a.expect_exit)


def main():
    a = parse_args()
    if not os.path.isfile(a.launch):
        print("launch_runner: no launch file %s" % a.launch, file=sys.stderr)
        return 2
    if not a.master and port_taken(a.ip, a.port):
        print("launch_runner: something already listens on %s:%d (a ROS master of another run?); "
              "choose another port" % (a.ip, a.port), file=sys.stderr)
        return 2
    os.environ.update(ROS_MASTER_URI=a.master or "http://%s:%d" % (a.ip, a.port), ROS_IP=a.ip)
    os.environ.pop("ROS_HOSTNAME", None)
    say = os.fdopen(os.dup(1), "w", buffering=1)  # the caller's stdout, for progress lines
    os.makedirs(os.path.dirname(os.path.abspath(a.log)), exist_ok=True)
    log = open(a.log, "w")
    os.dup2(log.fileno(), 1)
    os.dup2(log.fileno(), 2)
    if a.master and not wait_for_master(60.0):
        say.write("[rossini] %s: no ROS master at %s within 60 s\n" % (a.label, a.master))
        return 2
    ended, wall, died = watch(a, say)
    bad = [d for d in died if failed(a, d)]
    for d in bad:
        say.write("[rossini] %s: process %s died (exit code %s); see %s\n" % (a.label, d["name"], d["exit_code"], a.log))
    if ended == "timeout":
        say.write("[rossini] %s: stopped after the timeout of %.0f s wall\n" % (a.label, a.timeout))
    if a.status:
        write_json(a.status, {"ended": ended, "wall_s": round(wall, 1), "died": died, "failed": bad})
    if bad:
        return 3
    return 4 if ended == "timeout" else 0


if __name__ == "__main__":
    sys.exit(main())
