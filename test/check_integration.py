#!/usr/bin/python3
"""The user's client in a user's cell (test/integration/users_cell.launch, run by test/check_users_cell.py; issue 20
item 8): a rostest-style node that checks what rossini does.

The launch is test/integration/cell.launch: a user's cell in the namespace /cell (the simulated arm with a
ros_control-style velocity group controller topic, three depth cameras, an operator) that includes rossini's RS4,
safety-shell and execution launches from their packages. This node, in /cell too, plays the user's MoveIt: its
action client's types are named control_msgs/FollowJointTrajectory* as MoveIt's are (ROS 1 connects by MD5 sum).
It asserts, all in sim time:
  - idle: after RS4's first valid Separation and before the goal (at least IDLE_S), nothing on the controller's
    command topic;
  - the goal (home -> task 1's pre-place and place at the first box -> back, NOMINAL_S long, as MoveIt sends it)
    ends SUCCEEDED with error_code SUCCESSFUL, the arm within GOAL_TOLERANCE of the last point;
  - alone first: alpha >= 0.95 in some cycle before the operator enters (sim OPERATOR_ENTERS_S, his script);
  - near him (while he works at the first box, sim OPERATOR_NEAR_S): alpha < 0.8 in some cycle and some cycle bound
    by an ISO/TS 15066 row or the protective stop; the goal took longer than NOMINAL_S + 0.3 s;
  - in every cycle each control point's speed toward the human <= its ISO/TS 15066 limit (eq. 3.14; 1e-9 margin), and
    the ground-truth check (every cycle against the simulator's true operator) counts moving cycles and 0
    violations, 0 contacts;
  - the override outputs carry alpha: execution/speed_scaling's least value is the least alpha (within 0.01) and its
    largest >= 0.95; execution/speed_override is floor(100 x) of those, within [0, 100];
  - idle again: within 2 s of the result the layer reports it has stopped commanding, and then nothing on the
    command topic for IDLE_S.

It also measures the separation -> command path: for each RS4 Separation the execution layer used, the sim time
from its stamp (the newest cloud's) to the control cycle that first used it (ScalingState's separation_stamp).

Parameters (private): ~cell_file, ~ground_truth (the ground-truth check's JSON), ~timeout (wall s for the whole run),
~result_file (optional: the figures of the run as JSON, for test/check_users_cell.py, which runs this node in the
user's cell on one host and split over two).
"""
import json
import math
import os
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from rossini_control_msgs.msg import (FollowJointTrajectoryAction, FollowJointTrajectoryActionFeedback,
                                      FollowJointTrajectoryActionGoal, FollowJointTrajectoryActionResult,
                                      FollowJointTrajectoryGoal, FollowJointTrajectoryResult)
from rossini_msgs.msg import ScalingState, Separation
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, Int64
from trajectory_msgs.msg import JointTrajectoryPoint

IDLE_S = 1.5                   # [s] sim time watched for commands while no goal runs
READY_BY_S = 3.0               # [s] sim: RS4 must be valid by then (the operator enters at 5 s)
GOAL_AT_S = 3.0                # [s] sim time of the goal (MoveIt's trajectory starts then)
NOMINAL_S = 8.0                # [s] the trajectory's duration
OPERATOR_ENTERS_S = 5.0        # [s] test/integration/operator_walks_in.yaml: he stands outside until then
OPERATOR_NEAR_S = (6.2, 10.2)  # [s] he works at the first box's end (walk 1.2 m at 1 m/s, then 4 s)
GOAL_TOLERANCE = 0.01          # [rad] every joint at the end
RESULT_WITHIN_S = 40.0         # [s] sim, from the goal


def as_control_msgs(cls):
    """cls with its ROS type named control_msgs/<name>, as MoveIt's generated classes are (same MD5 sum)."""
    return type(cls.__name__, (cls,), {"_type": "control_msgs/" + cls.__name__})


MoveItGoal = as_control_msgs(FollowJointTrajectoryActionGoal)
MoveItResult = as_control_msgs(FollowJointTrajectoryActionResult)
MoveItFeedback = as_control_msgs(FollowJointTrajectoryActionFeedback)


class MoveItFollowJointTrajectoryAction(FollowJointTrajectoryAction):
    """The action spec actionlib's client takes its three message types from."""
    _type = "control_msgs/FollowJointTrajectoryAction"

    def __init__(self, *args, **kwds):
        super().__init__(*args, **kwds)
        self.action_goal, self.action_result, self.action_feedback = MoveItGoal(), MoveItResult(), MoveItFeedback()


def sim_now():
    return rospy.get_rostime().to_sec()


def wait_until(condition, wall_timeout, what):
    deadline = time.monotonic() + wall_timeout
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError(f"timed out ({wall_timeout:.0f} s wall) waiting for {what}")
        time.sleep(0.02)


class Recorder:
    """Everything the checks need, recorded as it arrives (sim time of arrival for the command topic)."""

    def __init__(self):
        self.lock = threading.Lock()
        self.first_valid_separation = None
        self.joint_state = None
        self.command_times = []
        self.cycles = []     # (stamp, alpha, binding, protective_stop, commanded, rows_kept)
        self.latencies = []  # [s] sim: cycle stamp - the stamp of the Separation it used first
        self.last_separation_stamp = None
        self.scaling = []    # execution/speed_scaling values
        self.override = []   # execution/speed_override values
        self.subs = [
            rospy.Subscriber("rs4/separation", Separation, self.on_separation, queue_size=10),
            rospy.Subscriber("joint_states", JointState, self.on_joints, queue_size=10),
            rospy.Subscriber("joint_group_velocity_controller/command", Float64MultiArray, self.on_command,
                             queue_size=2000, tcp_nodelay=True),
            rospy.Subscriber("execution/scaling_state", ScalingState, self.on_cycle, queue_size=5000, tcp_nodelay=True),
            rospy.Subscriber("execution/speed_scaling", Float64, self.on_scaling, queue_size=5000, tcp_nodelay=True),
            rospy.Subscriber("execution/speed_override", Int64, self.on_override, queue_size=5000, tcp_nodelay=True),
        ]

    def on_separation(self, m):
        if m.valid and self.first_valid_separation is None:
            self.first_valid_separation = m.header.stamp.to_sec()

    def on_joints(self, m):
        with self.lock:
            self.joint_state = (list(m.name), list(m.position), m.header.stamp.to_sec())

    def on_command(self, _m):
        with self.lock:
            self.command_times.append(sim_now())

    def on_cycle(self, m):
        kept = all(v <= lim + 1e-9 for v, lim in zip(m.velocities_toward_human, m.velocity_limits))
        with self.lock:
            if not m.separation_stamp.is_zero() and m.separation_stamp != self.last_separation_stamp:
                self.last_separation_stamp = m.separation_stamp
                self.latencies.append((m.header.stamp - m.separation_stamp).to_sec())
            self.cycles.append((m.header.stamp.to_sec(), m.alpha, m.binding, m.protective_stop, m.commanded, kept))

    def on_scaling(self, m):
        with self.lock:
            self.scaling.append(m.data)

    def on_override(self, m):
        with self.lock:
            self.override.append(m.data)


def moveit_goal(names, q_start, home, task_goals):
    """home -> pre-place -> place -> pre-place -> home (task 1's last two goals: the first box's centre end, 0.63 m
    from the operator's hands at its other end) in NOMINAL_S, stopping at each point, as a time-parametrized MoveIt
    plan would arrive (positions, velocities and accelerations at each point)."""
    goal = FollowJointTrajectoryGoal()
    goal.trajectory.joint_names = names
    for t, q in ((0.0, q_start), (2.5, task_goals[2]), (4.0, task_goals[3]), (5.5, task_goals[2]),
                 (NOMINAL_S, home)):
        p = JointTrajectoryPoint()
        p.positions = list(q)
        p.velocities = [0.0] * len(q)
        p.accelerations = [0.0] * len(q)
        p.time_from_start = rospy.Duration.from_sec(t)
        goal.trajectory.points.append(p)
    return goal


class UserCell(unittest.TestCase):
    def test_moveit_goal_in_a_users_cell(self):
        with open(rospy.get_param("~cell_file")) as f:
            cell = yaml.safe_load(f)
        robot = next(r for r in cell["robots"] if r["name"] == "arm")
        task_goals = next(t["goals"] for t in cell["tasks"] if t["task"] == 1)
        ground_truth = rospy.get_param("~ground_truth")
        timeout = float(rospy.get_param("~timeout", 300.0))
        t_wall0 = time.monotonic()
        rec = Recorder()
        client = actionlib.SimpleActionClient("execution/follow_joint_trajectory", MoveItFollowJointTrajectoryAction)
        wait_until(lambda: sim_now() > 0.0 and client.wait_for_server(rospy.Duration(0.2)), 120.0,
                   "the sim clock and the FollowJointTrajectory server in /cell/execution")
        wait_until(lambda: rec.first_valid_separation is not None and rec.joint_state is not None, 120.0,
                   "RS4's first valid Separation and the arm's joint state")
        self.assertLessEqual(rec.first_valid_separation, READY_BY_S,
                             "RS4 was valid only at %.2f s sim; the operator's script enters at %.1f s"
                             % (rec.first_valid_separation, OPERATOR_ENTERS_S))
        idle_from = sim_now()
        wait_until(lambda: sim_now() >= max(GOAL_AT_S, idle_from + IDLE_S), 60.0, "the goal's time")
        with rec.lock:
            idle_commands = [t for t in rec.command_times if t >= idle_from]
            names, q_start, _ = rec.joint_state
        self.assertEqual(idle_commands, [], "commands on the controller's topic while no goal ran (from %.2f s sim)"
                         % idle_from)
        self.assertLess(max(abs(a - b) for a, b in zip(q_start, robot["home"])), GOAL_TOLERANCE,
                        "the arm is not at home before the goal")

        t_goal = sim_now()
        client.send_goal(moveit_goal(names, q_start, robot["home"], task_goals))
        wait_until(lambda: client.get_state() in (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.REJECTED,
                                                  GoalStatus.PREEMPTED) or sim_now() > t_goal + RESULT_WITHIN_S,
                   max(30.0, timeout - (time.monotonic() - t_wall0) - 30.0), "the goal's result")
        t_result, wall_result = sim_now(), time.time()
        result = client.get_result()
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED,
                         "goal ended %s after %.1f s sim: %s" % (client.get_state(), t_result - t_goal,
                                                                 client.get_goal_status_text()))
        self.assertEqual(result.error_code, FollowJointTrajectoryResult.SUCCESSFUL, result.error_string)
        with rec.lock:
            q_end = rec.joint_state[1]
        self.assertLess(max(abs(a - b) for a, b in zip(q_end, robot["home"])), GOAL_TOLERANCE,
                        "the arm did not end at the trajectory's last point")
        duration = t_result - t_goal
        with rec.lock:
            near_alpha = [c[1] for c in rec.cycles if OPERATOR_NEAR_S[0] <= c[0] <= OPERATOR_NEAR_S[1]]
        self.assertGreater(duration, NOMINAL_S + 0.3, "the operator did not slow the goal down (%.2f s; least alpha "
                           "while he worked at the box %s)" % (duration, min(near_alpha) if near_alpha else None))

        # Idle again: the layer stops commanding once the arm is at rest, then the topic stays silent.
        wait_until(lambda: any(c[0] >= t_result and not c[4] for c in list(rec.cycles)), 30.0,
                   "a cycle without command after the result")
        t_rest = next(c[0] for c in list(rec.cycles) if c[0] >= t_result and not c[4])
        self.assertLess(t_rest - t_result, 2.0, "still commanding %.2f s after the result" % (t_rest - t_result))
        wait_until(lambda: sim_now() >= t_rest + IDLE_S, 30.0, "the idle window after the goal")
        with rec.lock:
            late = [t for t in rec.command_times if t > t_rest + 0.05]
        self.assertEqual(late, [], "commands on the controller's topic after the goal (from %.2f s sim)" % t_rest)

        with rec.lock:
            cycles = [c for c in rec.cycles if t_goal <= c[0] <= t_result]
            scaling, override = list(rec.scaling), list(rec.override)
        self.assertGreater(len(cycles), 0.8 * 250.0 * duration, "ScalingState of fewer than 80 % of the cycles")
        alone = [c[1] for c in cycles if c[0] < OPERATOR_ENTERS_S]
        near = [c for c in cycles if OPERATOR_NEAR_S[0] <= c[0] <= OPERATOR_NEAR_S[1]]
        self.assertTrue(alone and max(alone) >= 0.95, "alone, alpha stayed below 0.95 (max %s)"
                        % (max(alone) if alone else None))
        self.assertTrue(near, "no cycle while the operator worked at the first box")
        least_near = min(c[1] for c in near)
        self.assertLess(least_near, 0.8, "near the operator alpha stayed >= 0.8")
        bound = sum(1 for c in near if c[3] or c[2].startswith("iso:"))
        self.assertGreater(bound, 0, "no cycle near the operator bound by an ISO/TS 15066 row or the protective stop")
        broken = [c[0] for c in cycles if not c[5]]
        self.assertEqual(broken, [], "a control point above its ISO/TS 15066 limit (eq. 3.14) at these sim times")

        least_alpha = min(c[1] for c in cycles)
        self.assertTrue(scaling and override, "nothing on execution/speed_scaling or execution/speed_override")
        self.assertLess(abs(min(scaling) - least_alpha), 0.01, "speed_scaling's least %.3f, alpha's %.3f"
                        % (min(scaling), least_alpha))
        self.assertGreaterEqual(max(scaling), 0.95)
        self.assertTrue(all(0 <= v <= 100 for v in override), "speed_override outside [0, 100]")
        self.assertLessEqual(min(override), math.floor(100.0 * least_alpha + 1e-9) + 1)
        self.assertGreaterEqual(max(override), 95)

        # The ground-truth check writes its tally every 2 s (wall): wait for one written after the result.
        wait_until(lambda: os.path.exists(ground_truth) and os.path.getmtime(ground_truth) > wall_result + 0.1, 15.0,
                   "a ground-truth tally written after the result")
        with open(ground_truth) as f:
            tally = json.load(f)
        self.assertGreater(tally["moving_cycles"], 0, tally)
        self.assertEqual(tally["violations"], 0, tally)
        self.assertEqual(tally["contacts"], 0, tally)
        with rec.lock:
            latencies = sorted(rec.latencies)
        self.assertGreater(len(latencies), 0, "no control cycle used an RS4 Separation")
        p50, p95 = latencies[len(latencies) // 2], latencies[int(0.95 * (len(latencies) - 1))]
        rospy.loginfo("integration: goal %.2f s (nominal %.1f), least alpha near the operator %.3f, %d cycles bound "
                      "by him, ground truth: %d moving cycles, 0 violations, min distance %s m; separation -> command "
                      "%.1f / %.1f / %.1f ms (median / p95 / max, %d frames)", duration, NOMINAL_S, least_near, bound,
                      tally["moving_cycles"], tally["min_distance_m"], 1e3 * p50, 1e3 * p95, 1e3 * latencies[-1],
                      len(latencies))
        result_file = rospy.get_param("~result_file", "")
        if result_file:
            with open(result_file, "w") as f:
                json.dump({"goal_s": duration, "least_alpha_near": least_near, "bound_cycles": bound,
                           "moving_cycles": tally["moving_cycles"], "violations": tally["violations"],
                           "min_distance_m": tally["min_distance_m"], "separation_frames": len(latencies),
                           "latency_separation_to_command_s": {"median": p50, "p95": p95, "max": latencies[-1]}},
                          f, indent=1)


if __name__ == "__main__":
    rospy.init_node("check_integration")
    rostest.rosrun("rossini_system", "check_integration", UserCell)
