#!/usr/bin/env python3
"""Writes the shipped meshes (presets/meshes/*.obj) from the shapes defined below.

Run from anywhere: scripts/make-meshes.py. The output is deterministic, so running it again
reproduces the committed files byte for byte.

presets/meshes/bunny.obj is a low-poly bunny made here, not downloaded: a body, a head, two
ears, a tail and four feet, each a closed ellipsoid (its own "o" object) of latitude-longitude
rings, with counter-clockwise triangles seen from outside. The parts overlap where they join,
as separate closed shells do. Conventions as in the editor: nose along +Z, up +Y; the bunny is
centred on its bounding box and is about 1.5 long.

presets/meshes/bar.obj is a long box cut into many squares, so that a space warp can bend it
(presets/twister-bar.json; a box of 12 triangles cannot bend).
"""

import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rotate_x(p, degrees):
    a = math.radians(degrees)
    x, y, z = p
    return (x, y * math.cos(a) - z * math.sin(a), y * math.sin(a) + z * math.cos(a))


def ellipsoid(centre, radii, segments, rings, tilt=0.0):
    """An ellipsoid of the given radii, tilted about X by tilt degrees (positive turns +Y
    towards +Z) and centred on centre: a vertex at each pole and rings - 1 rings of segments
    vertices. Returns (vertices, triangles) with 0-based indices, counter-clockwise outside."""
    vertices = [(0.0, 1.0, 0.0)]
    for i in range(1, rings):
        polar = math.pi * i / rings
        for j in range(segments):
            azimuth = 2.0 * math.pi * j / segments
            vertices.append((math.sin(polar) * math.sin(azimuth), math.cos(polar),
                             math.sin(polar) * math.cos(azimuth)))
    vertices.append((0.0, -1.0, 0.0))
    south = len(vertices) - 1

    def ring(i, j):  # vertex j of ring i (1-based rings)
        return 1 + (i - 1) * segments + j % segments

    triangles = []
    for j in range(segments):
        triangles.append((0, ring(1, j), ring(1, j + 1)))
    for i in range(1, rings - 1):
        for j in range(segments):
            a, b = ring(i, j), ring(i, j + 1)
            c, d = ring(i + 1, j), ring(i + 1, j + 1)
            triangles.append((a, c, d))
            triangles.append((a, d, b))
    for j in range(segments):
        triangles.append((south, ring(rings - 1, j + 1), ring(rings - 1, j)))
    placed = []
    for v in vertices:
        p = rotate_x((v[0] * radii[0], v[1] * radii[1], v[2] * radii[2]), tilt)
        placed.append(tuple(c + o for c, o in zip(p, centre)))
    return placed, triangles


# (name, centre, radii, segments, rings, tilt in degrees)
BUNNY_PARTS = [
    ("body", (0.0, 0.45, -0.12), (0.36, 0.36, 0.52), 18, 10, 0.0),
    ("head", (0.0, 0.78, 0.42), (0.24, 0.23, 0.27), 16, 9, 0.0),
    ("ear_left", (0.1, 1.18, 0.32), (0.055, 0.27, 0.1), 10, 8, -18.0),
    ("ear_right", (-0.1, 1.18, 0.32), (0.055, 0.27, 0.1), 10, 8, -18.0),
    ("tail", (0.0, 0.55, -0.66), (0.12, 0.12, 0.1), 10, 6, 0.0),
    ("foot_front_left", (0.14, 0.14, 0.22), (0.08, 0.07, 0.14), 10, 6, 0.0),
    ("foot_front_right", (-0.14, 0.14, 0.22), (0.08, 0.07, 0.14), 10, 6, 0.0),
    ("foot_hind_left", (0.22, 0.12, -0.36), (0.1, 0.1, 0.22), 10, 6, 0.0),
    ("foot_hind_right", (-0.22, 0.12, -0.36), (0.1, 0.1, 0.22), 10, 6, 0.0),
]


def signed_volume(vertices, triangles):
    total = 0.0
    for a, b, c in triangles:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = vertices[a], vertices[b], vertices[c]
        total += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    return total / 6.0


def bunny_parts():
    """The parts as (name, vertices, triangles), centred together on their bounding box."""
    parts = [(name,) + ellipsoid(c, r, s, n, t) for name, c, r, s, n, t in BUNNY_PARTS]
    every = [v for _, vertices, _ in parts for v in vertices]
    centre = [(min(v[k] for v in every) + max(v[k] for v in every)) / 2.0 for k in range(3)]
    centred = []
    for name, vertices, triangles in parts:
        moved = [tuple(round(c - o, 6) + 0.0 for c, o in zip(v, centre)) for v in vertices]
        assert signed_volume(moved, triangles) > 0.0, name  # closed and outward
        centred.append((name, moved, triangles))
    return centred


def number(v):
    text = f"{v:.6f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def bunny_obj():
    parts = bunny_parts()
    vertex_count = sum(len(v) for _, v, _ in parts)
    triangle_count = sum(len(t) for _, _, t in parts)
    lines = [
        "# A low-poly bunny made by scripts/make-meshes.py (not downloaded): nose +Z, up +Y.",
        f"# {len(parts)} closed parts, {vertex_count} vertices, {triangle_count} triangles.",
    ]
    offset = 1
    for name, vertices, triangles in parts:
        lines.append(f"o {name}")
        for v in vertices:
            lines.append("v " + " ".join(number(c) for c in v))
        for t in triangles:
            lines.append("f " + " ".join(str(offset + i) for i in t))
        offset += len(vertices)
    return "\n".join(lines) + "\n"


def bar_obj(length=4.0, thickness=0.4, segments=80, across=4):
    """A bar along X, centred on the origin: the surface of a box length x thickness x
    thickness cut into segments along X and across along Y and Z, so that it can bend
    (presets/twister-bar.json). Vertices are the lattice points on the box's surface, shared
    between faces; every square is two triangles, counter-clockwise seen from outside."""
    counts = (segments, across, across)
    sizes = (length, thickness, thickness)
    index = {}
    vertices = []

    def vertex(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = len(vertices)
            vertices.append(tuple(round(n * s / c - s / 2.0, 6) + 0.0
                                  for n, s, c in zip(key, sizes, counts)))
        return index[key]

    triangles = []
    for axis in range(3):  # the two faces across this axis
        u, v = (axis + 1) % 3, (axis + 2) % 3  # (u, v, axis) is right-handed
        for high in (False, True):
            for a in range(counts[u]):
                for b in range(counts[v]):
                    corners = []
                    for da, db in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        key = [0, 0, 0]
                        key[axis] = counts[axis] if high else 0
                        key[u], key[v] = a + da, b + db
                        corners.append(vertex(*key))
                    if not high:  # seen from -axis: the other way round
                        corners.reverse()
                    triangles.append((corners[0], corners[1], corners[2]))
                    triangles.append((corners[0], corners[2], corners[3]))
    assert signed_volume(vertices, triangles) > 0.0  # closed and outward
    lines = [
        "# A bar made by scripts/make-meshes.py: %g x %g x %g along X, %d segments along it and %d"
        % (length, thickness, thickness, segments, across),
        f"# across, {len(vertices)} vertices, {len(triangles)} triangles (presets/twister-bar.json).",
    ]
    lines += ["v " + " ".join(number(c) for c in p) for p in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in t) for t in triangles]
    return "\n".join(lines) + "\n"


def main():
    folder = os.path.join(ROOT, "presets", "meshes")
    os.makedirs(folder, exist_ok=True)
    for name, text in (("bunny.obj", bunny_obj()), ("bar.obj", bar_obj())):
        path = os.path.join(folder, name)
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        print(os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()
