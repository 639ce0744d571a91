#!/usr/bin/python3
"""rostest checker of test/integration.test: rossini in a user's cell (issue 20 items 8 and 9), on one host and on
two. test/integration/users_cell.launch is the user's cell (cell.launch: namespace /cell, the user's URDF, a
ros_control-style controller topic, rossini's RS4, shells and execution launches) with the user's client
(check_integration.py, which asserts what rossini does with a MoveIt goal while the operator walks in).

1. One host: the whole cell in one roslaunch on loopback.
2. Two hosts: this checker creates two network namespaces joined by a veth pair (addresses HOST_A and HOST_B, which
   exist only inside them) and runs users_cell.launch host:=sensing in the first (the master, the simulated
   hardware, RS4, the shells) and host:=control in the second (the execution layer, the ground-truth check, the
   client), against the first's master. The namespaces are removed afterwards, also on failure.
It asserts that the client's checks passed in both runs (it exits 1 otherwise) and that the separation -> command
path (the sim time from an RS4 frame's stamp to the control cycle that first used it) on two hosts is within
MAX_EXTRA_P95_S of one host's at the p95: the veth adds well under a millisecond of wall time; the margin is the
machine's noise between two runs. Creating network namespaces needs root (CAP_NET_ADMIN): without it the test fails,
saying so.

Parameters (private): ~launch (users_cell.launch), ~runner, ~out, ~real_time_factor, ~timeout (wall s per run), ~port.
"""
import json
import os
import signal
import subprocess
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from system_run import read_suite_params, run_launch  # noqa: E402

HOST_A, HOST_B = "10.77.0.1", "10.77.0.2"  # inside the two namespaces only
MAX_EXTRA_P95_S = 0.025


def ip(*args):
    r = subprocess.run(["ip"] + list(args), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("ip %s: %s" % (" ".join(args), (r.stderr or r.stdout).strip()))


class TwoHosts:
    """Two network namespaces joined by a veth pair, each with its loopback up."""

    def __init__(self):
        tag = "%d" % (os.getpid() % 100000)
        self.a, self.b = "rossini_a_" + tag, "rossini_b_" + tag
        veth_a, veth_b = "rsa" + tag, "rsb" + tag
        try:
            ip("netns", "add", self.a)
            ip("netns", "add", self.b)
            ip("link", "add", veth_a, "type", "veth", "peer", "name", veth_b)
            ip("link", "set", veth_a, "netns", self.a)
            ip("link", "set", veth_b, "netns", self.b)
            for ns, dev, addr in ((self.a, veth_a, HOST_A), (self.b, veth_b, HOST_B)):
                ip("-n", ns, "addr", "add", addr + "/30", "dev", dev)
                ip("-n", ns, "link", "set", dev, "up")
                ip("-n", ns, "link", "set", "lo", "up")
        except RuntimeError:
            self.remove()
            raise

    def remove(self):
        for ns in (self.a, self.b):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)


def runner_command(ns, runner, launch, out, port, timeout, extra, args):
    return (["ip", "netns", "exec", ns, "/usr/bin/python3", runner, "--port", str(port), "--log",
             os.path.join(out, "launch.log"), "--timeout", str(timeout), "--status", os.path.join(out, "status.json"),
             "--label", os.path.basename(out)] + extra + [launch] + args)


def status(out):
    try:
        with open(os.path.join(out, "status.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def figures(out):
    path = os.path.join(out, "users_cell.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


class UsersCell(unittest.TestCase):
    def test_one_host_then_two(self):
        read_suite_params(self, 11560, 240.0)
        rtf = "real_time_factor:=%s" % self.rtf
        one = os.path.join(self.out, "one_host")
        for d in (one, os.path.join(self.out, "sensing"), os.path.join(self.out, "control")):
            os.makedirs(d, exist_ok=True)
            for f in ("users_cell.json", "status.json", "ground_truth.json"):
                if os.path.exists(os.path.join(d, f)):
                    os.remove(os.path.join(d, f))
        _, died = run_launch(self.runner, self.launch, one, self.port, self.timeout, "cell/users_cell",
                             ["out:=" + one, "host:=all", rtf])
        self.assertEqual(died, [], "one host: the client's checks failed or a process died; see %s/launch.log" % one)
        single = figures(one)
        self.assertIsNotNone(single, "one host: the client wrote no figures; see %s/launch.log" % one)

        try:
            hosts = TwoHosts()
        except RuntimeError as e:
            self.fail("two hosts need network namespaces (root): %s" % e)
        sensing, control = os.path.join(self.out, "sensing"), os.path.join(self.out, "control")
        port = self.port + 1
        a = b = None
        try:
            a = subprocess.Popen(runner_command(hosts.a, self.runner, self.launch, sensing, port, self.timeout,
                                                ["--ip", HOST_A], ["out:=" + sensing, "host:=sensing", rtf]))
            b = subprocess.Popen(runner_command(hosts.b, self.runner, self.launch, control, port, self.timeout,
                                                ["--ip", HOST_B, "--master", "http://%s:%d" % (HOST_A, port),
                                                 "--expect-exit", "cell/users_cell"],
                                                ["out:=" + control, "host:=control", rtf]))
            b.wait(timeout=self.timeout + 60)
            a.send_signal(signal.SIGINT)
            a.wait(timeout=60)
        finally:
            for proc in (a, b):
                if proc is not None and proc.poll() is None:
                    proc.kill()
            hosts.remove()
        st_a, st_b = status(sensing), status(control)
        self.assertIsNotNone(st_b, "control host: no status; see %s/launch.log" % control)
        self.assertEqual(st_b["failed"], [], "control host: the client's checks failed or a process died; see "
                         "%s/launch.log" % control)
        self.assertIsNotNone(st_a, "sensing host: no status; see %s/launch.log" % sensing)
        self.assertEqual(st_a["failed"], [], "sensing host: a process died; see %s/launch.log" % sensing)
        split = figures(control)
        self.assertIsNotNone(split, "two hosts: the client wrote no figures; see %s/launch.log" % control)

        l1, l2 = single["latency_separation_to_command_s"], split["latency_separation_to_command_s"]
        rospy.loginfo("check_users_cell: separation -> command, one host %.1f / %.1f ms, two hosts %.1f / %.1f ms "
                      "(median / p95, sim time); goal %.2f / %.2f s; %d / %d frames", 1e3 * l1["median"],
                      1e3 * l1["p95"], 1e3 * l2["median"], 1e3 * l2["p95"], single["goal_s"], split["goal_s"],
                      single["separation_frames"], split["separation_frames"])
        with open(os.path.join(self.out, "two_hosts.json"), "w") as f:
            json.dump({"one_host": single, "two_hosts": split}, f, indent=1)
        self.assertLessEqual(l2["p95"], l1["p95"] + MAX_EXTRA_P95_S,
                             "two hosts: the separation -> command p95 grew by more than %.0f ms"
                             % (1e3 * MAX_EXTRA_P95_S))


if __name__ == "__main__":
    rospy.init_node("check_users_cell")
    rostest.rosrun("rossini_system", "check_users_cell", UsersCell)
