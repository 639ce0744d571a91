#!/usr/bin/python3
"""Install-space check (issue 20 item 5): install the workspace, hide the source tree, run a composed launch.

Usage: check_install.py --root ROOT --ws WS --port P --junit FILE [--timeout S] [--work DIR]

1. `ninja -C WS/build install` (CMAKE_INSTALL_PREFIX = WS/install).
2. In a mount namespace of its own (unshare -m; root only), ROOT is covered by an empty directory and only the install
   space is mounted back at its own path, so nothing of the source tree, the build tree or the devel space can be
   read. There, with a clean environment that sources WS/install/setup.bash alone, the installed
   rossini_bringup/launch_runner.py runs the installed rossini_bringup/datalogic.launch (every layer: depth cameras,
   RS4, shells, OE-DTW monitor, MILP scheduler, execution, simulator) on 127.0.0.1:P, without snapshots. Before
   it, each installed report tool of rossini_bringup (REPORT_TOOLS) answers --help (its imports found there).
3. From outside, a ROS node on that master waits until RS4 has published a Separation and the robot has finished a
   task (a TaskEvent SUCCEEDED of the robot), then stops the launch. It fails if that does not happen within
   --timeout wall seconds, if a process of the launch died, if rospack inside found a package outside the
   install space, or if a report tool is missing or failed.

Writes one JUnit test case to FILE; exit status 0 when it passed.
"""
import argparse
import json
import os
import pathlib
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from xml.sax.saxutils import quoteattr

PACKAGES = ["rossini_bringup", "rossini_rs4", "rossini_execution", "rossini_cognitive", "rossini_description"]
# The reports and tables of ./rossini demo and replay (rossini_bringup/scripts), and the Gantt chart they draw
REPORT_TOOLS = [("rossini_bringup", t) for t in ("lab_report.py", "use_case_report.py", "workshift_report.py",
                                                  "cbf_report.py", "predictable_report.py", "replay_summary.py",
                                                  "flexible_table.py", "composition_row.py", "demo_performance.py")]
REPORT_TOOLS.append(("rossini_cognitive", "gantt.py"))


def inner_script(root, install, run_dir, port, launch_timeout):
    """The shell script run in the mount namespace: hide ROOT, keep INSTALL, run the launch from INSTALL."""
    keep = run_dir / "keep_install"
    hide = run_dir / "empty_root"
    rel = install.relative_to(root) if install.is_relative_to(root) else None
    lines = ["set -eu", "mount --make-rprivate /", f"mkdir -p {shlex.quote(str(keep))} {shlex.quote(str(hide))}",
             f"mount --bind {shlex.quote(str(install))} {shlex.quote(str(keep))}"]
    if rel is not None:
        lines.append(f"mkdir -p {shlex.quote(str(hide / rel))}")
    lines.append(f"mount --bind {shlex.quote(str(hide))} {shlex.quote(str(root))}")
    if rel is not None:
        lines.append(f"mount --bind {shlex.quote(str(keep))} {shlex.quote(str(install))}")
    env = (f"HOME={shlex.quote(str(run_dir))} PATH=/usr/bin:/bin ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 "
           f"ROS_HOME={shlex.quote(str(run_dir / 'ros_home'))} ROS_MASTER_URI=http://127.0.0.1:{port}")
    where = " ".join(f'"$(rospack find {p})"' for p in PACKAGES)
    tools = "; ".join(f'if "$(catkin_find --first-only {pkg} {t})" --help >/dev/null 2>&1; then echo "{t} ok"; '
                      f'else echo "{t} FAILED"; fi' for pkg, t in REPORT_TOOLS)
    body = (f"source {shlex.quote(str(install / 'setup.bash'))} && "
            f"ls -A {shlex.quote(str(root))} > {shlex.quote(str(run_dir / 'visible.txt'))} && "
            f"echo \"packages: {where}\" > {shlex.quote(str(run_dir / 'rospack.txt'))} && "
            f"{{ {tools}; }} > {shlex.quote(str(run_dir / 'tools.txt'))} 2>&1 && "
            f"exec \"$(catkin_find --first-only rossini_bringup launch_runner.py)\" --port {port} "
            f"--log {shlex.quote(str(run_dir / 'launch.log'))} --status {shlex.quote(str(run_dir / 'status.json'))} "
            f"--until {shlex.quote(str(run_dir / 'stop'))} --timeout {launch_timeout} --label install "
            f"\"$(rospack find rossini_bringup)/launch/datalogic.launch\" snapshots:=false real_time_factor:=0.7 "
            f"out:={shlex.quote(str(run_dir / 'out'))}")
    lines.append(f"cd {shlex.quote(str(run_dir))}")
    lines.append(f"exec env -i {env} /bin/bash -c {shlex.quote(body)}")
    return "\n".join(lines) + "\n"


def watch(port, timeout, launcher):
    """Waits on the launch's master for RS4's Separation and a robot task SUCCEEDED; returns a failure or None."""
    os.environ["ROS_MASTER_URI"] = f"http://127.0.0.1:{port}"
    os.environ.setdefault("ROS_IP", "127.0.0.1")
    import rosgraph
    import rospy
    from rossini_msgs.msg import Separation, TaskEvent

    t0 = time.monotonic()
    while not rosgraph.is_master_online():
        if launcher.poll() is not None:
            return f"the launch ended (exit {launcher.returncode}) before its master came up"
        if time.monotonic() - t0 > 60:
            return "no master on 127.0.0.1:%d after 60 s" % port
        time.sleep(0.5)
    rospy.init_node("install_check", anonymous=True, disable_signals=True)
    seen = {"separation": None, "robot_task": None}

    def on_separation(_msg):
        if seen["separation"] is None:
            seen["separation"] = time.monotonic() - t0

    def on_event(msg):
        if msg.event == TaskEvent.SUCCEEDED and msg.agent == TaskEvent.AGENT_ROBOT and seen["robot_task"] is None:
            seen["robot_task"] = (time.monotonic() - t0, msg.task_id)

    rospy.Subscriber("/rs4/separation", Separation, on_separation, queue_size=1)
    rospy.Subscriber("/cognitive/task_events", TaskEvent, on_event, queue_size=50)
    last = 0.0
    while time.monotonic() - t0 < timeout:
        if seen["separation"] is not None and seen["robot_task"] is not None:
            print("install: RS4 Separation after %.0f s, robot task %s SUCCEEDED after %.0f s (wall)"
                  % (seen["separation"], seen["robot_task"][1], seen["robot_task"][0]), flush=True)
            return None
        if launcher.poll() is not None:
            return f"the launch ended (exit {launcher.returncode}) before a robot task succeeded: {seen}"
        if time.monotonic() - last > 15:
            last = time.monotonic()
            print("install: %.0f s, separation %s, robot task %s" % (last - t0, seen["separation"] is not None,
                                                                     seen["robot_task"]), flush=True)
        time.sleep(0.2)
    return f"no RS4 Separation and robot task SUCCEEDED within {timeout} s (seen: {seen})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", type=pathlib.Path, required=True)
    ap.add_argument("--ws", type=pathlib.Path, required=True)
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--junit", type=pathlib.Path, required=True)
    ap.add_argument("--timeout", type=float, default=180.0, help="[s] wall time for the launch to get there")
    ap.add_argument("--work", type=pathlib.Path, help="run directory (default: a temporary one)")
    args = ap.parse_args()
    root, ws = args.root.resolve(), args.ws.resolve()
    install = ws / "install"
    failure = None
    t_start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="rossini_install_") as tmp:
        run_dir = (args.work or pathlib.Path(tmp)).resolve()
        build = None
        if run_dir.is_relative_to(root):
            failure = f"the run directory {run_dir} is inside {root}, which the check hides"
        elif run_dir.exists() and any(run_dir.iterdir()) and not (run_dir / "inner.sh").exists():
            failure = f"{run_dir} is not empty and not an earlier check's run directory"
        else:
            # A run directory of an earlier check: nothing of it may stand for this run's results.
            if run_dir.exists():
                shutil.rmtree(run_dir)
            run_dir.mkdir(parents=True)
            build = subprocess.run(["ninja", "-C", str(ws / "build"), "install"], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True)
        if failure is None and build.returncode != 0:
            failure = "ninja install failed:\n" + build.stdout[-4000:]
        elif failure is None and os.geteuid() != 0:
            failure = "the source tree can be hidden only as root (unshare -m); run the check as root"
        elif failure is None:
            script = run_dir / "inner.sh"
            script.write_text(inner_script(root, install, run_dir, args.port, int(args.timeout) + 60))
            with open(run_dir / "namespace.log", "w") as log:
                launcher = subprocess.Popen(["unshare", "-m", "/bin/bash", str(script)], stdout=log,
                                            stderr=subprocess.STDOUT)
                try:
                    failure = watch(args.port, args.timeout, launcher)
                finally:
                    (run_dir / "stop").touch()
                    try:
                        launcher.wait(timeout=60)
                    except subprocess.TimeoutExpired:
                        launcher.kill()
                        launcher.wait()
            namespace_log = (run_dir / "namespace.log").read_text()
            # Under ROOT only the first directory of the install space's path may be left (.ws of .ws/install).
            allowed = {install.relative_to(root).parts[0]} if install.is_relative_to(root) else set()
            listing = (run_dir / "visible.txt").read_text().split() if (run_dir / "visible.txt").exists() else None
            if failure is None and (listing is None or set(listing) - allowed):
                failure = f"the source tree was not hidden in the namespace ({root} showed {listing})"
            where = (run_dir / "rospack.txt").read_text() if (run_dir / "rospack.txt").exists() else ""
            if failure is None and (not where or any(str(install) not in w for w in where.split()[1:])):
                failure = f"rospack found a package outside {install}: {where.strip()}"
            said = (run_dir / "tools.txt").read_text().splitlines() if (run_dir / "tools.txt").exists() else []
            if failure is None and said != [f"{t} ok" for _, t in REPORT_TOOLS]:
                failure = f"installed report tools missing or failing (--help): {said}"
            try:
                status = json.loads((run_dir / "status.json").read_text())
            except (OSError, ValueError):
                status = None
            if failure is None and (status is None or status.get("failed")):
                failure = f"a process of the launch died or the runner wrote no status: {status}"
            if failure:
                log_tail = (run_dir / "launch.log").read_text()[-3000:] if (run_dir / "launch.log").exists() else ""
                failure += "\n--- namespace ---\n" + namespace_log[-2000:] + "\n--- launch.log (end) ---\n" + log_tail
    wall = time.monotonic() - t_start
    args.junit.parent.mkdir(parents=True, exist_ok=True)
    case = ('<testcase classname="install" name="datalogic_from_install_space" time="%.1f">' % wall
            + (f"<failure message={quoteattr(failure)}/>" if failure else "") + "</testcase>")
    args.junit.write_text(f'<testsuite name="install" tests="1" failures="{1 if failure else 0}" time="{wall:.1f}">{case}</testsuite>\n')
    if failure:
        print("install: FAILED\n" + failure, file=sys.stderr)
        return 1
    print("install: passed in %.0f s" % wall)
    return 0


if __name__ == "__main__":
    sys.exit(main())
