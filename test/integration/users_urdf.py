#!/usr/bin/python3
"""The user's robot_description of test/integration/cell.launch: rossini's UR10e URDF as a URDF of the user's own
would have it, with meshes for collision geometry and none of rossini's conventions (issue 20 item 4). Each collision
capsule of rossini's URDF (a cylinder named "capsule") becomes an STL mesh of that closed cylinder, written to OUT_DIR
and named by a file:// URI; the end spheres go. Prints the URDF (roslaunch's <param command=...>).

Usage: users_urdf.py URDF OUT_DIR
"""
import math
import os
import re
import struct
import sys


def cylinder_triangles(r, length, n=32):
    lo, hi = -length / 2.0, length / 2.0
    tri = []
    for i in range(n):
        a0, a1 = 2 * math.pi * i / n, 2 * math.pi * (i + 1) / n
        p0 = (r * math.cos(a0), r * math.sin(a0))
        p1 = (r * math.cos(a1), r * math.sin(a1))
        l0, l1, h0, h1 = (p0[0], p0[1], lo), (p1[0], p1[1], lo), (p0[0], p0[1], hi), (p1[0], p1[1], hi)
        tri += [(l0, l1, h1), (l0, h1, h0), ((0, 0, lo), l1, l0), ((0, 0, hi), h0, h1)]
    return tri


def write_stl(path, triangles):
    with open(path, "wb") as f:
        f.write(b"rossini integration test: a user's collision mesh".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


def main():
    urdf, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    with open(urdf) as f:
        text = f.read()
    count = [0]

    def to_mesh(m):
        origin, radius, length = m.group(1), float(m.group(2)), float(m.group(3))
        count[0] += 1
        path = os.path.join(out_dir, "collision_%d.stl" % count[0])
        write_stl(path, cylinder_triangles(radius, length))
        return "<collision>\n      %s\n      <geometry><mesh filename=\"file://%s\"/></geometry>\n    </collision>" % (
            origin, path)

    text = re.sub(r'<collision name="capsule">\s*(<origin[^>]*/>)\s*<geometry><cylinder radius="([0-9.eE+-]+)" '
                  r'length="([0-9.eE+-]+)"/></geometry>\s*</collision>', to_mesh, text)
    text = re.sub(r'\s*<collision name="capsule_end_[ab]">.*?</collision>', "", text, flags=re.S)
    if count[0] == 0 or 'name="capsule' in re.sub(r"<!--.*?-->|<visual.*?</visual>", "", text, flags=re.S):
        sys.exit("users_urdf.py: %s is not a URDF of rossini's capsule convention" % urdf)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
