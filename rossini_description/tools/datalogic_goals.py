#!/usr/bin/python3
"""Goal configurations of the Datalogic cell's robot tasks (rossini_description/cells/datalogic.yaml).

usage: datalogic_goals.py        prints the `goals:` rows of tasks 1-8, then (as a comment) the smallest distance
                                 between the operator's wrists at work and the axes of the robot's links

Task i moves carton i of the robot's 2 x 2 block at the centre end of box 1 (tasks 1-4) or box 2 (tasks 5-8)
into cell i of the 2 x 2 block at that end of the box. Goals: pre-grasp (0.2 m above), grasp (3 cm below the
carton top), pre-place (0.2 m above), place; the TCP is 0.15 m beyond tool0 along its z axis, pointing down.
Solved by damped least squares on the position and the tool axis (wrist_3 kept at 0) with the UR10e DH
parameters (Universal Robots support article 45257, the ones of urdf/ur10e.urdf), the base at (0, 0.37, 0.80)
yawed +pi/2 as in the cell file.
"""
import numpy as np

D = [0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655]  # [m]
A = [0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0]  # [m]
ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]  # [rad]
BASE_XYZ, BASE_YAW = (0.0, 0.37, 0.80), np.pi / 2
TCP = 0.15  # [m] beyond tool0
CARTON_TOP = 0.81 + 0.105  # [m] carton on the box floor (1 cm above the table top)
GRASP_Z = CARTON_TOP - 0.03
ABOVE = 0.2  # [m] pre-grasp / pre-place height above grasp / place


def dh(a, alpha, d, theta):
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])


def fk(q):
    """World pose of the TCP (4x4)."""
    T = np.eye(4)
    c, s = np.cos(BASE_YAW), np.sin(BASE_YAW)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = BASE_XYZ
    for i in range(6):
        T = T @ dh(A[i], ALPHA[i], D[i], q[i])
    tcp = np.eye(4)
    tcp[2, 3] = TCP
    return T @ tcp


def residual(q, p):
    T = fk(q)
    return np.concatenate([p - T[:3, 3], np.cross(T[:3, 2], [0.0, 0.0, -1.0])])


def solve(p, seed):
    q = np.array(seed, float)
    for _ in range(500):
        e = residual(q, p)
        if np.linalg.norm(e) < 1e-9:
            break
        J = np.zeros((6, 5))
        for j in range(5):
            dq = np.zeros(6)
            dq[j] = 1e-6
            J[:, j] = -(residual(q + dq, p) - e) / 1e-6
        q[:5] += J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(6), e)
    e = residual(q, p)
    if np.linalg.norm(e) > 1e-5:
        raise SystemExit("datalogic_goals: no solution for the TCP at %s (residual %.2e)" % (p, np.linalg.norm(e)))
    return q


def link_points(q):
    """Points along the robot's link axes (segments between the DH frame origins, and tool0 -> TCP) [m, world]."""
    T = np.eye(4)
    c, s = np.cos(BASE_YAW), np.sin(BASE_YAW)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = BASE_XYZ
    origins = []
    for i in range(6):
        T = T @ dh(A[i], ALPHA[i], D[i], q[i])
        origins.append(T[:3, 3].copy())
    origins.append((T @ np.array([0.0, 0.0, TCP, 1.0]))[:3])
    return np.array([a + (b - a) * t for a, b in zip(origins[:-1], origins[1:]) for t in np.linspace(0.0, 1.0, 8)])


def wrist_points(work_point):
    """Where rossini_sim's operator puts his wrists while he works at an area centred on `work_point`, facing +y:
    0.12 m either side of it, +-0.06 m laterally, up to 0.12 m forward, +-0.06 m vertically (the task motions at
    amplitude 0.12 m, src/rossini_sim/src/task_motion.cpp)."""
    pts = []
    for side in (-1.0, 1.0):
        for lateral in np.linspace(-0.06, 0.06, 3):
            for forward in np.linspace(0.0, 0.12, 3):
                for up in (-0.06, 0.06):
                    pts.append(np.array(work_point) + [side * 0.12 + lateral, forward, up])
    return np.array(pts)


def main():
    worst = float("inf")
    for task in range(1, 9):
        side = -1.0 if task <= 4 else 1.0
        k = (task - 1) % 4
        x = side * (0.115, 0.04)[k % 2]
        carton = np.array([x, (-0.06, 0.0)[k // 2], GRASP_Z])
        cell = np.array([x, (-0.31, -0.25)[k // 2], GRASP_Z])
        q = np.array([-1.0, -1.5, 1.8, -1.9, -1.571, 0.0] if side < 0 else [-0.2, -1.5, 1.8, -1.9, -1.571, 0.0])
        print("  - task: %d   # carton at (%.2f, %.2f), cell at (%.2f, %.2f)" % (task, carton[0], carton[1], cell[0], cell[1]))
        path = []
        for p in (carton + [0, 0, ABOVE], carton, cell + [0, 0, ABOVE], cell):
            q = solve(p, q)
            path.append(q.copy())
            print("      - [%s]" % ", ".join("%.3f" % v for v in q))
        wrists = wrist_points((side * 1.025, -0.28, 1.0))  # the centre of the task's area, at human_sim's work height
        nearest = min(np.min(np.linalg.norm(link_points(qa + (qb - qa) * t)[:, None, :] - wrists[None, :, :], axis=2))
                      for qa, qb in zip(path[:-1], path[1:]) for t in np.linspace(0.0, 1.0, 6))
        worst = min(worst, nearest)
    print("# smallest distance between the operator's wrists at work and the robot's link axes, at the goals and on "
          "the straight joint paths between them: %.3f m" % worst)


if __name__ == "__main__":
    main()
