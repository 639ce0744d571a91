#!/usr/bin/python3
"""Experiment driver of the collaborative transport of thesis section 6.2.5 (rossini_bringup/launch/cbf.launch).

Plays the timed command script `~commands` (sim time; what the thesis' operator said to the voice assistant and
what the experimenter switched): R(t) on /mobile/cbf_radius, the phase's rossini_msgs/CbfMode on /mobile/cbf_mode
(the sphere's centre and the weights W), and the controller on or off through /mobile/cbf_enable. It records every
rossini_msgs/CbfState and every joint state of the robot, draws the safe set and the load for the snapshots
(/snapshot/cbf_markers: the sphere of radius R around its centre, the end effector, and while carried the load between
the gripper and the operator's wrist: a picture only, the simulator has no load; the cell's markers keep drawing
the load on the pick table and the place target), and at
`~duration` writes into `~out`:
  cbf_state.csv   t, enabled, ok, mode, R, distance |x_ee - centre|, h_follow, min_safety_h, slacks, solve time,
                  the measured base lateral speed, the fastest arm joint, the base's forward speed, the end
                  effector and the operator's follow joint [m], the base pose (x, y [m], yaw [rad]) (one row per
                  `~record_period`)
  fig6_13.png     the distance end effector - centre against the safe set [0, R(t)] over time (Fig. 6.13)
  summary.json    the figures test/check_cbf.py asserts and the report prints, among them where the gripper was
                  when the load was taken and when it was placed against the grip points of the cell's load
                  (`~cell_file`, the script's `load: {object, target, grip}`)
  progress.json   every 5 s of sim time: the controller, its mode, R and the distance (rossini_bringup/scripts/launch_runner.py)
then exits (the node is required: the launch ends with it). Exits non-zero naming what is missing if no CbfState or
joint state arrives, or the enable service does not come up.
"""
import csv
import json
import math
import os
import sys
import threading
import time
from xml.etree import ElementTree

import rospy
import yaml
from geometry_msgs.msg import Point
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import SetBool
from visualization_msgs.msg import Marker, MarkerArray
from rossini_msgs.msg import CbfMode, CbfState

# Topic names: rossini_ros/topics.h (kCbfState, kCbfRadius, kCbfMode, kCbfEnable, kJointStates).
STATE_TOPIC = "/mobile/cbf_state"
RADIUS_TOPIC = "/mobile/cbf_radius"
MODE_TOPIC = "/mobile/cbf_mode"
ENABLE_SERVICE = "/mobile/cbf_enable"
JOINTS_TOPIC = "/joint_states"
MARKER_TOPIC = "/snapshot/cbf_markers"
CENTRES = {"follow_joint": CbfMode.CENTRE_FOLLOW_JOINT, "end_effector": CbfMode.CENTRE_END_EFFECTOR}
COMMAND_KEYS = {"t", "enable", "radius", "ramp", "mode", "load"}
LOAD_STATES = {"at_pick", "carried", "placed"}


def load_script(path):
    """The command script: {modes: {name: {centre, base_weight, arm_weight, orientation}}, commands: [{t, enable?, radius?,
    ramp?, mode?, load?}]} in rising t; `ramp` [s] (with radius) moves the published R linearly from the last one to the
    new one over that time (a gentle "closer"), else R jumps (the controller's radius_rate_limit still bounds dR/dt).
    Raises ValueError naming the file and the entry."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    if not isinstance(doc, dict) or set(doc) - {"modes", "commands", "load"}:
        raise ValueError("%s: expected the keys modes, commands (and load)" % path)
    modes = {}
    for name, m in (doc.get("modes") or {}).items():
        if not isinstance(m, dict) or set(m) != {"centre", "base_weight", "arm_weight", "orientation"}:
            raise ValueError("%s: modes.%s: needs exactly centre, base_weight, arm_weight, orientation" % (path, name))
        if not isinstance(m["orientation"], bool):
            raise ValueError("%s: modes.%s.orientation: must be true or false" % (path, name))
        if m["centre"] not in CENTRES:
            raise ValueError("%s: modes.%s.centre: '%s' is not one of %s" % (path, name, m["centre"], sorted(CENTRES)))
        modes[name] = m
    commands, last = [], -math.inf
    for i, c in enumerate(doc.get("commands") or []):
        where = "%s: commands[%d]" % (path, i)
        if not isinstance(c, dict) or "t" not in c or set(c) - COMMAND_KEYS:
            raise ValueError("%s: needs t and only %s" % (where, sorted(COMMAND_KEYS)))
        if not float(c["t"]) >= last:
            raise ValueError("%s.t: %s is before the previous command's" % (where, c["t"]))
        last = float(c["t"])
        if "mode" in c and c["mode"] not in modes:
            raise ValueError("%s.mode: '%s' is not in modes" % (where, c["mode"]))
        if "radius" in c and not float(c["radius"]) > 0:
            raise ValueError("%s.radius: must be > 0 m" % where)
        if "ramp" in c and ("radius" not in c or not float(c["ramp"]) > 0):
            raise ValueError("%s.ramp: needs a radius and must be > 0 s" % where)
        if "load" in c and c["load"] not in LOAD_STATES:
            raise ValueError("%s.load: '%s' is not one of %s" % (where, c["load"], sorted(LOAD_STATES)))
        commands.append(c)
    if not commands:
        raise ValueError("%s: no commands" % path)
    load = doc.get("load") or {}
    return modes, commands, load


def grip_points(cell_file, load):
    """(pick, place) [m, cell frame]: the gripper's point on the load where it lies on the pick table and where it
    lies on the place target. `load` is the script's {object, target, grip}: the cell's two box objects (their boxes
    axis-aligned but for yaw) and the grip point in the load's own frame (centre of its box). The placed load lies on
    the target's top face, centred on it. Raises ValueError naming what is missing."""
    with open(cell_file) as f:
        cell = yaml.safe_load(f)
    objects = {o.get("id"): o for o in cell.get("objects") or []}
    names = (load.get("object"), load.get("target"))
    for n in names:
        if n not in objects or objects[n].get("type") != "box":
            raise ValueError("%s: no box object '%s' (the command script's load.object / load.target)" % (cell_file, n))
    grip = load.get("grip")
    if not (isinstance(grip, list) and len(grip) == 3):
        raise ValueError("the command script's load.grip: expected [x, y, z] in the load's frame [m]")
    obj, target = objects[names[0]], objects[names[1]]

    def at(centre, yaw):
        c, s = math.cos(yaw), math.sin(yaw)
        return (centre[0] + c * grip[0] - s * grip[1], centre[1] + s * grip[0] + c * grip[1], centre[2] + grip[2])

    pick = at(obj["pose"]["xyz"], obj["pose"].get("rpy", [0, 0, 0])[2])
    t = target["pose"]["xyz"]
    placed = (t[0], t[1], t[2] + target["size"][2] / 2.0 + obj["size"][2] / 2.0)
    return pick, at(placed, target["pose"].get("rpy", [0, 0, 0])[2]), obj["size"]


def chain_joints(urdf):
    """The URDF's moving joints in file order (for the mir100_ur10e model: base_x, base_y, base_yaw, the arm)."""
    root = ElementTree.fromstring(urdf)
    return [j.get("name") for j in root.iter("joint") if j.get("type") != "fixed"]


def percentile(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))]


class Recorder:
    """CbfState and joint-state samples; the joint-state derived speeds are matched to the CbfState of the same
    stamp (both come from the same robot_sim step)."""

    def __init__(self, joint_names):
        self.lock = threading.Lock()
        self.joint_names = joint_names
        self.index = None
        self.speeds = {}       # stamp -> (lateral, forward, fastest arm joint, (base x, y, yaw))
        self.states = []       # dicts, one per CbfState
        self.last_state = None

    def on_joints(self, m):
        if self.index is None:
            if not all(n in m.name for n in self.joint_names):
                return
            self.index = [list(m.name).index(n) for n in self.joint_names]
        if len(m.velocity) < len(m.name) or len(m.position) < len(m.name):
            return
        p = [m.position[i] for i in self.index]
        v = [m.velocity[i] for i in self.index]
        c, s = math.cos(p[2]), math.sin(p[2])
        lateral = -s * v[0] + c * v[1]   # the base's speed across its heading (6.26 forbids it)
        forward = c * v[0] + s * v[1]
        arm = max(abs(x) for x in v[3:])
        with self.lock:
            self.speeds[m.header.stamp.to_sec()] = (lateral, forward, arm, tuple(p[:3]))
            if len(self.speeds) > 2000:
                for k in sorted(self.speeds)[:1000]:
                    del self.speeds[k]

    def on_state(self, m):
        t = m.header.stamp.to_sec()
        with self.lock:
            lateral, forward, arm, base = self.speeds.get(t, (float("nan"),) * 3 + ((float("nan"),) * 3,))
            self.states.append({
                "t": t, "enabled": m.enabled, "ok": m.ok, "error": m.error, "mode": m.mode, "R": m.radius,
                "d": m.follow_distance, "h_follow": m.h_follow, "min_safety_h": m.min_safety_h,
                "follow_slack": m.follow_slack, "max_safety_slack": m.max_safety_slack,
                "orientation_slack": m.orientation_slack, "solve_time": m.solve_time, "lateral": lateral,
                "forward": forward, "arm": arm, "iterations": m.iterations, "safety_stage": m.safety_stage,
                "ee": (m.end_effector.x, m.end_effector.y, m.end_effector.z),
                "wrist": (m.follow_joint.x, m.follow_joint.y, m.follow_joint.z), "base": base})
            self.last_state = m


class Markers:
    """The safe set and the (pictured) load for the snapshots."""

    def __init__(self, size):
        self.pub = rospy.Publisher(MARKER_TOPIC, MarkerArray, queue_size=1, latch=True)
        self.size = size
        self.state = "at_pick"
        self.grip = None   # (end effector, wrist) when the load was taken

    @staticmethod
    def deleted(mid, frame, stamp):
        m = Marker()
        m.header.frame_id, m.header.stamp = frame, stamp
        m.ns, m.id, m.action = "cbf", mid, Marker.DELETE
        return m

    def marker(self, mid, kind, frame, stamp):
        m = Marker()
        m.header.frame_id, m.header.stamp = frame, stamp
        m.ns, m.id, m.type, m.action = "cbf", mid, kind, Marker.ADD
        m.pose.orientation.w = 1.0
        return m

    def publish(self, s):
        if s is None:
            return
        frame, stamp = s.header.frame_id, s.header.stamp
        sphere = self.marker(0, Marker.SPHERE, frame, stamp)
        sphere.pose.position = s.follow_center
        sphere.scale.x = sphere.scale.y = sphere.scale.z = 2.0 * s.radius
        sphere.color.r, sphere.color.g, sphere.color.b, sphere.color.a = 0.2, 0.4, 1.0, 0.25 if s.enabled else 0.08
        ee = self.marker(1, Marker.SPHERE, frame, stamp)
        ee.pose.position = s.end_effector
        ee.scale.x = ee.scale.y = ee.scale.z = 0.06
        ee.color.g, ee.color.a = 0.9, 1.0
        if self.state != "carried":   # the cell's own markers draw the load on the pick table and the place target
            self.pub.publish(MarkerArray(markers=[sphere, ee, self.deleted(2, frame, stamp)]))
            return
        load = self.marker(2, Marker.CUBE, frame, stamp)
        load.color.r, load.color.g, load.color.b, load.color.a = 0.85, 0.6, 0.25, 0.9
        a = (s.end_effector.x, s.end_effector.y, s.end_effector.z)
        b = (s.follow_joint.x, s.follow_joint.y, s.follow_joint.z)
        yaw = math.atan2(b[1] - a[1], b[0] - a[0])
        load.pose.position = Point(*[(x + y) / 2.0 for x, y in zip(a, b)])
        load.pose.orientation.z, load.pose.orientation.w = math.sin(yaw / 2.0), math.cos(yaw / 2.0)
        load.scale.x, load.scale.y, load.scale.z = max(0.2, math.dist(a, b)), self.size[1], self.size[2]
        self.pub.publish(MarkerArray(markers=[sphere, ee, load]))


def phases_of(commands, duration):
    """[(start, end, mode name, enabled)] from the command script."""
    out, mode, enabled, t = [], "", False, 0.0
    for c in commands + [{"t": duration}]:
        tc = float(c["t"])
        if tc > t:
            if out and out[-1][2:] == (mode, enabled):   # a command that changed only R: the same phase
                out[-1] = (out[-1][0], tc, mode, enabled)
            else:
                out.append((t, tc, mode, enabled))
        t = tc
        mode = c.get("mode", mode)
        enabled = c.get("enable", enabled)
    return out


def gripper_at(states, commands, state, point):
    """Where the end effector was at the command that set the load to `state` (the last cycle before it), and its
    distance to `point`: {t, end_effector, point, distance, horizontal, vertical} or None without such a command."""
    c = next((c for c in commands if c.get("load") == state), None)
    if c is None:
        return None
    before = [s for s in states if s["t"] <= float(c["t"])]
    if not before:
        return None
    ee = before[-1]["ee"]
    return {"t": float(c["t"]), "end_effector": [round(x, 4) for x in ee], "point": [round(x, 4) for x in point],
            "distance": round(math.dist(ee, point), 4), "horizontal": round(math.dist(ee[:2], point[:2]), 4),
            "vertical": round(ee[2] - point[2], 4)}


def summarize(states, commands, modes, duration, settle, band_margin, mode_settle, grips):
    """The figures of summary.json over the recorded cycles. Outside the sphere counts from band_margin [m] beyond R
    on (the soft follow row's slack within it is reported as follow_max_excess_m); the speeds per kind of mode from
    mode_settle [s] after the mode started (the robot brakes from the last phase's motion first)."""
    enabled = [s for s in states if s["enabled"]]
    # "Active": enabled, and since this enabling the end effector has been inside [0, R] once (the controller
    # brings it back in when it is switched on with the operator out of reach; that return is reported apart).
    active, inside, was_enabled, enable_t, returns = [], False, False, 0.0, []
    for s in states:
        if s["enabled"] and not was_enabled:
            inside, enable_t = False, s["t"]
        was_enabled = s["enabled"]
        if not s["enabled"] or not math.isfinite(s["d"]):
            continue
        if not inside and s["d"] <= s["R"]:
            inside = True
            returns.append({"enabled_at": round(enable_t, 3), "inside_after_s": round(s["t"] - enable_t, 3)})
        if inside and s["t"] - enable_t >= settle:
            active.append(s)
    excess = [s["d"] - s["R"] for s in active]
    out_of_band = []   # intervals with d > R, and whether the controller was on
    cur = None
    for s in states:
        out = math.isfinite(s["d"]) and s["d"] > s["R"] + band_margin
        if out and cur is None:
            cur = {"start": s["t"], "end": s["t"], "started_enabled": s["enabled"], "enabled": s["enabled"],
                   "max_excess": s["d"] - s["R"]}
        elif out:
            cur["end"], cur["max_excess"] = s["t"], max(cur["max_excess"], s["d"] - s["R"])
            cur["enabled"] = cur["enabled"] or s["enabled"]
        elif cur is not None:
            out_of_band.append(cur)
            cur = None
    if cur is not None:
        out_of_band.append(cur)
    significant = [dict(i, start=round(i["start"], 3), end=round(i["end"], 3), max_excess=round(i["max_excess"], 4))
                   for i in out_of_band if i["end"] - i["start"] >= 0.1]
    settled, mode, mode_start = [], None, 0.0
    active_ids = {id(s) for s in active}
    for s in states:
        if s["mode"] != mode:
            mode, mode_start = s["mode"], s["t"]
        if id(s) in active_ids and s["t"] - mode_start >= mode_settle:
            settled.append(s)

    def over(mode_filter, key):
        vals = [abs(s[key]) for s in settled if mode_filter(s["mode"]) and math.isfinite(s[key])]
        return max(vals) if vals else float("nan")

    def travel(mode_filter, key):
        """integral of |key| dt over the settled cycles of these modes"""
        total, last = 0.0, None
        for s in settled:
            if mode_filter(s["mode"]) and math.isfinite(s[key]) and last is not None and 0.0 < s["t"] - last < 0.02:
                total += abs(s[key]) * (s["t"] - last)
            last = s["t"]
        return total

    base_only = {n for n, m in modes.items() if m["arm_weight"] >= 10.0 * m["base_weight"]}
    arm_only = {n for n, m in modes.items() if m["base_weight"] >= 10.0 * m["arm_weight"]}
    solve = [s["solve_time"] for s in enabled if s["solve_time"] > 0.0]
    lateral = [abs(s["lateral"]) for s in states if math.isfinite(s["lateral"])]
    safety = [s["min_safety_h"] for s in enabled if math.isfinite(s["min_safety_h"])]
    stamps = [s["t"] for s in states]
    gaps = [b - a for a, b in zip(stamps, stamps[1:])]
    return {
        "duration_s": duration,
        "cycles": len(states),
        "first_cycle_s": stamps[0] if stamps else float("nan"),
        "last_cycle_s": stamps[-1] if stamps else float("nan"),
        "max_cycle_gap_s": max(gaps) if gaps else float("nan"),
        "cycles_matched_to_joint_states": sum(1 for s in states if math.isfinite(s["lateral"])),
        "enabled_cycles": len(enabled),
        "active_cycles": len(active),
        "not_ok_enabled_cycles": sum(1 for s in enabled if not s["ok"]),
        "first_errors": sorted({s["error"] for s in enabled if not s["ok"]})[:5],
        "settle_s": settle,
        "band_margin_m": band_margin,
        "mode_settle_s": mode_settle,
        "returns_inside": returns,
        "follow_max_excess_m": max(excess) if excess else float("nan"),
        "follow_max_slack": max((s["follow_slack"] for s in active), default=float("nan")),
        "out_of_band": significant,
        "min_safety_h_m": min(safety) if safety else float("nan"),
        "max_safety_slack": max((s["max_safety_slack"] for s in enabled), default=float("nan")),
        "safety_stage_cycles": sum(1 for s in enabled if s["safety_stage"]),
        "max_lateral_speed_m_s": max(lateral) if lateral else float("nan"),
        "base_only_modes": sorted(base_only),
        "arm_only_modes": sorted(arm_only),
        "max_arm_speed_base_only_rad_s": over(lambda m: m in base_only, "arm"),
        "max_base_speed_base_only_m_s": over(lambda m: m in base_only, "forward"),
        "max_base_speed_arm_only_m_s": over(lambda m: m in arm_only, "forward"),
        "max_arm_speed_arm_only_rad_s": over(lambda m: m in arm_only, "arm"),
        "base_travel_base_only_m": travel(lambda m: m in base_only, "forward"),
        "arm_travel_base_only_rad": travel(lambda m: m in base_only, "arm"),
        "base_travel_arm_only_m": travel(lambda m: m in arm_only, "forward"),
        "arm_travel_arm_only_rad": travel(lambda m: m in arm_only, "arm"),
        "solve_time_median_us": 1e6 * percentile(solve, 50),
        "solve_time_p99_us": 1e6 * percentile(solve, 99),
        "solve_time_max_us": 1e6 * max(solve) if solve else float("nan"),
        "max_iterations": max((s["iterations"] for s in enabled), default=0),
        "phases": [{"start": a, "end": b, "mode": m, "enabled": e} for a, b, m, e in phases_of(commands, duration)],
        "gripper_at_pick": gripper_at(states, commands, "carried", grips[0]),
        "gripper_at_place": gripper_at(states, commands, "placed", grips[1]),
    }


def plot(states, summary, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = [s["t"] for s in states]
    fig, ax = plt.subplots(figsize=(11, 4.2))
    ax.fill_between(t, 0.0, [s["R"] for s in states], color="#4a78ff", alpha=0.3, lw=0, label="safe set [0, R(t)]")
    ax.plot(t, [s["d"] for s in states], color="#1a9e3a", lw=1.3, label="|x_ee - centre|")
    off = [p for p in summary["phases"] if not p["enabled"]]
    for i, p in enumerate(off):
        ax.axvspan(p["start"], p["end"], color="0.5", alpha=0.25, lw=0, label="controller off" if i == 0 else None)
    top = max([s["R"] for s in states] + [s["d"] for s in states if math.isfinite(s["d"])] + [0.1])
    for p in summary["phases"]:
        if p["enabled"] and p["mode"]:
            ax.text((p["start"] + p["end"]) / 2.0, top * 1.04, p["mode"], ha="center", va="bottom", fontsize=8)
    ax.set_ylim(0.0, top * 1.15)
    ax.set_xlabel("sim time [s]")
    ax.set_ylabel("distance [m]")
    ax.set_title("End effector in the safe set of (6.22) (cf. thesis Fig. 6.13)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    rospy.init_node("cbf_transport")
    out = rospy.get_param("~out")
    duration = float(rospy.get_param("~duration", 45.0))
    record_period = float(rospy.get_param("~record_period", 0.01))
    settle = float(rospy.get_param("~settle", 0.5))
    band_margin = float(rospy.get_param("~band_margin", 0.08))
    mode_settle = float(rospy.get_param("~mode_settle", 1.0))
    try:
        modes, commands, load = load_script(rospy.get_param("~commands"))
        pick, place, size = grip_points(rospy.get_param("~cell_file"), load)
    except (OSError, ValueError, KeyError, TypeError, yaml.YAMLError) as e:
        rospy.logfatal("cbf_transport: bad command script or cell: %s", e)
        sys.exit(2)
    os.makedirs(out, exist_ok=True)
    for f in ("summary.json", "cbf_state.csv", "fig6_13.png"):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))

    rec = Recorder(chain_joints(rospy.get_param("robot_description")))
    markers = Markers(size)
    rospy.Subscriber(JOINTS_TOPIC, JointState, rec.on_joints, queue_size=200, tcp_nodelay=True)
    rospy.Subscriber(STATE_TOPIC, CbfState, rec.on_state, queue_size=200, tcp_nodelay=True)
    radius_pub = rospy.Publisher(RADIUS_TOPIC, Float64, queue_size=10, latch=True)
    mode_pub = rospy.Publisher(MODE_TOPIC, CbfMode, queue_size=10, latch=True)
    try:
        rospy.wait_for_service(ENABLE_SERVICE, timeout=60.0)
    except rospy.ROSException:
        rospy.logfatal("cbf_transport: the service %s did not come up within 60 s: is rossini_mobile/CbfNodelet "
                       "loaded?", ENABLE_SERVICE)
        sys.exit(3)
    enable = rospy.ServiceProxy(ENABLE_SERVICE, SetBool)
    deadline = time.time() + 60.0
    while not rospy.is_shutdown() and rec.last_state is None:
        if time.time() > deadline:
            rospy.logfatal("cbf_transport: no rossini_msgs/CbfState on %s within 60 s wall: does the controller get "
                           "/joint_states?", STATE_TOPIC)
            sys.exit(3)
        rospy.sleep(0.05)
    rospy.loginfo("cbf_transport: %d commands over %.0f s sim time, out %s", len(commands), duration, out)
    pending = list(commands)
    next_marker, next_progress = 0.0, 5.0
    radius, ramp = None, None   # the last published R; (t0, t1, R0, R1) of a ramp under way
    while not rospy.is_shutdown() and rospy.Time.now().to_sec() < duration:
        now = rospy.Time.now().to_sec()
        while pending and float(pending[0]["t"]) <= now:
            c = pending.pop(0)
            if "radius" in c:
                if "ramp" in c and radius is not None:
                    ramp = (now, now + float(c["ramp"]), radius, float(c["radius"]))
                else:
                    ramp, radius = None, float(c["radius"])
                    radius_pub.publish(Float64(radius))
            if "mode" in c:
                m = modes[c["mode"]]
                mode_pub.publish(CbfMode(name=c["mode"], centre=CENTRES[m["centre"]], base_weight=float(m["base_weight"]),
                                         arm_weight=float(m["arm_weight"]), orientation=m["orientation"]))
            if "enable" in c:
                enable(bool(c["enable"]))
            if "load" in c:
                markers.state = c["load"]
            rospy.loginfo("cbf_transport: t %.2f s: %s", now, ", ".join("%s %s" % (k, v) for k, v in c.items() if k != "t"))
        if ramp is not None:
            t0, t1, r0, r1 = ramp
            radius = r1 if now >= t1 else r0 + (r1 - r0) * (now - t0) / (t1 - t0)
            radius_pub.publish(Float64(radius))
            if now >= t1:
                ramp = None
        if now >= next_marker:
            with rec.lock:
                last = rec.last_state
            markers.publish(last)
            next_marker = now + 0.05
        if now >= next_progress:
            with rec.lock:
                s = rec.states[-1] if rec.states else None
            if s:
                rospy.loginfo("cbf_transport: t %.0f / %.0f s: %s, mode '%s', R %.2f m, |x_ee - centre| %.2f m, "
                              "min safety h %.3f m", now, duration, "on" if s["enabled"] else "off", s["mode"], s["R"],
                              s["d"], s["min_safety_h"])
                with open(os.path.join(out, "progress.json"), "w") as f:   # printed by rossini_bringup/scripts/launch_runner.py
                    json.dump({"sim_t": round(now, 1), "controller": "on" if s["enabled"] else "off",
                               "mode": s["mode"], "R": round(s["R"], 2), "ee_to_centre": round(s["d"], 2)}, f)
            next_progress = now + 5.0
        rospy.sleep(0.005)

    with rec.lock:
        states = list(rec.states)
    if not states:
        rospy.logfatal("cbf_transport: no CbfState recorded")
        sys.exit(3)
    summary = summarize(states, commands, modes, duration, settle, band_margin, mode_settle, (pick, place))
    with open(os.path.join(out, "cbf_state.csv"), "w", newline="") as f:
        w = csv.writer(f)
        keys = ["t", "enabled", "ok", "mode", "R", "d", "h_follow", "min_safety_h", "follow_slack", "orientation_slack",
                "max_safety_slack", "solve_time", "lateral", "forward", "arm"]
        w.writerow(keys + ["ee_x", "ee_y", "ee_z", "wrist_x", "wrist_y", "wrist_z", "base_x", "base_y", "base_yaw"])
        next_t = -math.inf
        for s in states:
            if s["t"] >= next_t:
                w.writerow([int(s[k]) if isinstance(s[k], bool) else s[k] for k in keys] + list(s["ee"]) + list(s["wrist"])
                           + list(s["base"]))
                next_t = s["t"] + record_period
    plot(states, summary, os.path.join(out, "fig6_13.png"))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    rospy.loginfo("cbf_transport: %d cycles (%d on); max follow excess %.4f m while active, min safety h %.4f m, "
                  "max lateral base speed %.2e m/s; %s", summary["cycles"], summary["enabled_cycles"],
                  summary["follow_max_excess_m"], summary["min_safety_h_m"], summary["max_lateral_speed_m_s"],
                  os.path.join(out, "summary.json"))


if __name__ == "__main__":
    main()
