#!/usr/bin/env python3
"""Writes the shipped presets (presets/*.json) from the motions defined below.

Run from anywhere: scripts/make-presets.py. The output is deterministic, so running it again
reproduces the committed files byte for byte.

Conventions (as in the editor): right-handed, +Y up, metres. A key pose is a position and a
rotation, a unit quaternion in glTF order [x, y, z, w]. A pose's local K axis (+Z) is its
forward direction and J (+Y) its up, as in the lecture's pose(T, U).

Every quaternion is computed from axis-angle rotations and normalised in double precision, so
its norm is 1 to about 1e-16, far inside the loader's 1e-9 tolerance: the presets load without
warnings. Positions are rounded to millimetres to keep the files readable.
"""

import json
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def axis_angle(axis, degrees):
    """The unit quaternion [x, y, z, w] of a rotation by degrees about axis."""
    x, y, z = normalize(axis)
    half = math.radians(degrees) / 2.0
    s = math.sin(half)
    return normalize([x * s, y * s, z * s, math.cos(half)])


def multiply(a, b):
    """Hamilton product a * b of quaternions [x, y, z, w]: rotate by b, then by a."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]


def rotate(q, v):
    """v rotated by the unit quaternion q."""
    p = multiply(multiply(q, [v[0], v[1], v[2], 0.0]), [-q[0], -q[1], -q[2], q[3]])
    return p[:3]


def clean(values):
    """Writes -0.0 as 0.0: the sign of a zero component carries no meaning here."""
    return [0.0 if c == 0.0 else c for c in values]


def key_pose(position, rotation):
    rotation = normalize(rotation)
    assert abs(math.sqrt(sum(c * c for c in rotation)) - 1.0) < 1e-12
    return {"position": clean([round(c, 3) for c in position]), "rotation": clean(rotation)}


def default_motion():
    """Five poses moving along +X, each turned from the last by 80-110 degrees about a
    differently tilted axis, so every segment is a clearly visible screw."""
    turns = [
        ([0.0, 1.0, 1.0], 80.0),
        ([1.0, 1.0, 0.0], 110.0),
        ([-1.0, 2.0, 1.0], 90.0),
        ([1.0, 0.5, -1.0], 100.0),
    ]
    positions = [[-6.0, 0.0, 0.0], [-3.0, 1.5, 1.0], [0.0, 0.5, -1.0], [3.0, 2.0, 0.0],
                 [6.0, 1.0, 1.0]]
    rotation = [0.0, 0.0, 0.0, 1.0]
    poses = [key_pose(positions[0], rotation)]
    for (axis, degrees), position in zip(turns, positions[1:]):
        rotation = multiply(axis_angle(axis, degrees), rotation)
        poses.append(key_pose(position, rotation))
    return poses


def two_poses_motion():
    """The lecture's two-control-pose example: one screw with a large rotation (135 degrees)
    about a tilted axis together with a translation, part of it along the axis."""
    return [
        key_pose([-2.5, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]),
        key_pose([2.5, 1.5, -1.0], axis_angle([1.0, 2.0, 0.5], 135.0)),
    ]


def aircraft_rotation(heading, pitch, roll):
    """Heading about world +Y (positive turns the nose from +Z towards +X, which is to the left
    with +Y up), then pitch about the local X axis (positive is nose up), then roll about the
    local forward axis (negative lowers the left wing, banking into a left turn)."""
    yaw_q = axis_angle([0.0, 1.0, 0.0], heading)
    pitch_q = axis_angle([1.0, 0.0, 0.0], -pitch)
    roll_q = axis_angle([0.0, 0.0, 1.0], roll)
    return multiply(multiply(yaw_q, pitch_q), roll_q)


def flying_path_motion():
    """A plane's flight: take-off run, climb, a banked climbing left turn, wings level, a
    descending right turn and the approach. Consecutive poses differ by pitch, heading and roll together,
    so the segments turn about many different axes. Each position follows the last along the
    mean of the two forward directions, as a plane flies."""
    attitudes = [  # (heading, pitch, roll) in degrees, distance flown to reach it
        ((0.0, 0.0, 0.0), 0.0),
        ((0.0, 20.0, 0.0), 8.0),
        ((30.0, 10.0, -35.0), 8.0),
        ((90.0, 0.0, -45.0), 9.0),
        ((150.0, -5.0, -30.0), 9.0),
        ((180.0, 0.0, 0.0), 7.0),
        ((135.0, -10.0, 40.0), 8.0),
        ((90.0, -5.0, 0.0), 8.0),
    ]
    poses = []
    position = [0.0, 0.0, 0.0]
    previous_forward = None
    for (heading, pitch, roll), distance in attitudes:
        rotation = aircraft_rotation(heading, pitch, roll)
        forward = rotate(rotation, [0.0, 0.0, 1.0])
        if previous_forward is not None:
            step = normalize([a + b for a, b in zip(previous_forward, forward)])
            position = [p + distance * s for p, s in zip(position, step)]
        poses.append(key_pose(position, rotation))
        previous_forward = forward
    return poses


def flying_loop_motion():
    """A closed circuit of eight poses: an oval flown clockwise seen from above (a right-hand
    circuit), climbing on one long side and descending on the other, banked into the turn by
    up to 30 degrees where it is tightest. Each pose's nose follows the tangent of the oval, so
    consecutive poses differ by 35 to 70 degrees of heading, pitch and roll together."""
    count, half_length, half_width = 8, 14.0, 9.0
    poses = []
    for k in range(count):
        angle = 2.0 * math.pi * k / count
        position = [half_length * math.sin(angle), 4.0 + 3.0 * math.sin(angle),
                    -half_width * math.cos(angle)]
        velocity = [half_length * math.cos(angle), 3.0 * math.cos(angle),
                    half_width * math.sin(angle)]
        along = [-half_length * math.sin(angle), half_width * math.cos(angle)]  # d(velocity) in x, z
        ground_speed = math.hypot(velocity[0], velocity[2])
        heading = math.degrees(math.atan2(velocity[0], velocity[2]))
        pitch = math.degrees(math.atan2(velocity[1], ground_speed))
        # The signed curvature of the ground track, scaled so the tightest turn banks 30 degrees.
        curvature = (velocity[2] * along[0] - velocity[0] * along[1]) / ground_speed ** 3
        roll = -30.0 * curvature / (half_length / half_width ** 2)
        poses.append(key_pose(position, aircraft_rotation(heading, pitch, roll)))
    return poses


def screwbender_motion():
    """Six control poses in the manner of the ScrewBender figure (Powell & Rossignac 2008): a
    box moving left to right along a gentle S, each pose turned 60 to 75 degrees from the last
    about a differently tilted axis, so the polyscrew visibly kinks at every pose and
    subdivision has something to smooth."""
    turns = [
        ([1.0, 1.0, 0.0], 70.0),
        ([0.0, 1.0, 1.0], -65.0),
        ([1.0, -0.5, 1.0], 75.0),
        ([-1.0, 1.0, 0.5], 60.0),
        ([0.5, 1.0, -1.0], 70.0),
    ]
    positions = [[-7.5, 0.0, 0.0], [-4.5, 1.5, 1.0], [-1.5, 2.0, -0.5], [1.5, 0.5, -1.0],
                 [4.5, 1.5, 0.5], [7.5, 0.5, 0.0]]
    rotation = [0.0, 0.0, 0.0, 1.0]
    poses = [key_pose(positions[0], rotation)]
    for (axis, degrees), position in zip(turns, positions[1:]):
        rotation = multiply(axis_angle(axis, degrees), rotation)
        poses.append(key_pose(position, rotation))
    return poses


def number(v):
    return json.dumps(v)  # repr: the shortest text that reads back as exactly v


def preset_text(name, poses, closed=False, interpolation="screw", scheme="polyscrew", levels=4,
                s=None):
    """The preset as motionlab writes it (core/preset/motion_section.cpp): the motion fields in the order
    keyposes, closed, interpolation, scheme, levels, s. Like the writer, s is written for the
    scheme "jspline" (default 0.5) and otherwise only when it differs from the default."""
    if scheme == "jspline" and s is None:
        s = 0.5
    if scheme != "jspline" and s == 0.5:
        s = None
    lines = [
        "{",
        '  "format": "motionlab-preset",',
        '  "version": 1,',
        f'  "name": {json.dumps(name)},',
        '  "motion": {',
        '    "keyposes": [',
    ]
    for i, pose in enumerate(poses):
        position = ", ".join(number(c) for c in pose["position"])
        rotation = ", ".join(number(c) for c in pose["rotation"])
        lines += [
            "      {",
            f'        "position": [{position}],',
            f'        "rotation": [{rotation}]',
            "      }" + ("," if i + 1 < len(poses) else ""),
        ]
    lines += [
        "    ],",
        f'    "closed": {json.dumps(closed)},',
        f'    "interpolation": {json.dumps(interpolation)},',
        f'    "scheme": {json.dumps(scheme)},',
        f'    "levels": {json.dumps(levels)}' + ("," if s is not None else ""),
    ]
    if s is not None:
        lines.append(f'    "s": {number(float(s))}')
    lines += [
        "  }",
        "}",
    ]
    return "\n".join(lines) + "\n"


def readable(value, depth=0):
    """value as core/preset/json.cpp's dumpReadable writes it: objects one field per line,
    indented by 2 spaces a level, arrays of scalars on one line, other arrays one element per
    line, floats in the shortest form that reads back exactly."""
    pad = "  " * (depth + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        fields = [f"{pad}{json.dumps(k)}: {readable(v, depth + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(fields) + "\n" + "  " * depth + "}"
    if isinstance(value, list):
        if all(not isinstance(e, (dict, list)) for e in value):
            return "[" + ", ".join(readable(e, depth + 1) for e in value) + "]"
        return ("[\n" + ",\n".join(pad + readable(e, depth + 1) for e in value) + "\n" +
                "  " * depth + "]")
    return json.dumps(value)


# The bug world's defaults (core/bugs/spec.h), which every bug preset writes out in full, as a
# save does.
BUG_PHYSICS = {
    "repulsion_radius": 5.0, "repulsion_gain": 1.0, "attraction_radius": 3.0,
    "attraction_gain": 1.0, "linear_friction": 0.1, "angular_friction": 0.05, "vicinity": 10.0,
    "follow_gap": 0.0, "sumo_pull": 0.3, "guide_speed": 0.2, "chase_speed": 0.3, "guide_lead": 2.0,
    "waypoint_reach": 1.0,
}
BUG_GAIT = {
    "legs": 6, "hip_radius": 0.8, "rest_radius": 1.8, "zone_radius": 0.5, "step_height": 0.3,
    "gravity": 0.1, "swing_speed": 0.25, "mapping": "linear", "coordination": "independent",
}
SUMO_MASS = 2.0  # the default mass of a sumo bug


def bug(behavior, position, heading_degrees=0.0, mass=None, target=None, waypoints=None,
        path=None):
    """One bug as a save writes it: behavior, mass, position, heading (radians), then a target,
    waypoints or a path (key poses [x, y, heading in degrees], closed, speed; written with the
    heading in radians)."""
    entry = {
        "behavior": behavior,
        "mass": float(mass if mass is not None else (SUMO_MASS if behavior == "sumo" else 1.0)),
        "position": [float(c) for c in position],
        "heading": math.radians(heading_degrees) if heading_degrees else 0.0,
    }
    if target is not None:
        entry["target"] = [float(c) for c in target]
    if waypoints is not None:
        entry["waypoints"] = [[float(c) for c in w] for w in waypoints]
    if path is not None:
        keyposes, closed, speed = path
        entry["path"] = {
            "keyposes": [[float(x), float(y), math.radians(h) if h else 0.0]
                         for x, y, h in keyposes],
            "closed": closed,
            "speed": float(speed),
        }
    return entry


def bug_preset_text(name, bugs, ring=None, trees=(), physics=None, gait=None, seed=1, dt=1.0):
    """A preset with only a bugs section, in the order core/preset/bugs_section.cpp writes it."""
    world = {}
    if ring is not None:
        centre, radius = ring
        world["ring"] = {"centre": [float(c) for c in centre], "radius": float(radius)}
    world["trees"] = [{"position": [float(c) for c in p], "radius": float(r)} for p, r in trees]
    section = {
        "world": world,
        "physics": dict(BUG_PHYSICS, **(physics or {})),
        "gait": dict(BUG_GAIT, **(gait or {})),
        "bugs": bugs,
        "seed": seed,
        "dt": float(dt),
    }
    document = {"format": "motionlab-preset", "version": 1, "name": name, "bugs": section}
    return readable(document) + "\n"


def circle(centre, radius, count, start_degrees=0.0):
    """count waypoints evenly around a circle, anticlockwise."""
    return [[round(centre[0] + radius * math.cos(math.radians(start_degrees + 360.0 * k / count)), 3),
             round(centre[1] + radius * math.sin(math.radians(start_degrees + 360.0 * k / count)), 3)]
            for k in range(count)]


def sumo_ring():
    """The lecture's sumo: your bug (controlled) holding the centre against one sumo bug of four
    times its mass, which keeps pulling towards it. Left alone, your bug is charged and pushed
    out within a few dozen steps; in the editor, dodge. The vicinity covers the whole ring."""
    return bug_preset_text(
        "sumo ring",
        [bug("controlled", [0.0, 0.0], 0.0, target=[0.0, 0.0]),
         bug("sumo", [10.0, 0.0], 180.0, mass=4.0)],
        ring=([0.0, 0.0], 15.0), physics={"vicinity": 30.0, "sumo_pull": 0.5})


def sumo_brawl():
    """Several sumo bugs of different masses at once, and your bug holding the centre: each sumo
    goes for the nearest bug still in the ring, so they also push one another out."""
    sumos = [bug("sumo", [10.0 * math.cos(math.radians(a)), 10.0 * math.sin(math.radians(a))],
                 a + 180.0, mass=m)
             for a, m in [(0.0, 2.0), (90.0, 3.0), (180.0, 2.5), (270.0, 1.5)]]
    return bug_preset_text(
        "sumo brawl",
        [bug("controlled", [0.0, 0.0], 45.0, target=[0.0, 0.0])] + sumos,
        ring=([0.0, 0.0], 16.0), physics={"vicinity": 32.0, "sumo_pull": 0.5},
        gait={"mapping": "sine"}, seed=7)


def aggressive():
    """Aggressive bugs going for the heads of the nearest bugs (within 20): two that walk loops,
    two idle ones, and one another."""
    walkers = [bug("controlled", [-10.0, 0.0], 90.0, waypoints=circle([-10.0, 6.0], 6.0, 6, 270.0)),
               bug("controlled", [12.0, 4.0], -90.0, waypoints=circle([12.0, -2.0], 6.0, 6, 90.0))]
    hunters = [bug("aggressive", p, h) for p, h in
               [([-2.0, 12.0], -90.0), ([2.0, -10.0], 90.0), ([-18.0, -8.0], 30.0),
                ([20.0, 10.0], 200.0)]]
    idle = [bug("idle", [0.0, 0.0], 0.0), bug("idle", [4.0, 18.0], 135.0)]
    return bug_preset_text("aggressive", walkers + hunters + idle, physics={"vicinity": 20.0},
                           gait={"coordination": "tripod"}, seed=3)


def submissive_conga():
    """A conga line: a controlled leader walking a wide loop and six submissive followers, each
    falling in behind the nearest bug in front of it that heads its way. A follow gap of 3 keeps
    each follower's centre 5 behind the one it follows, out of its repulsion (with the lecture's
    gap of 0 every follower would push the one in front), and more friction than the lecture's
    damps the sway that would otherwise grow down the line."""
    leader = bug("controlled", [0.0, 0.0], 0.0, waypoints=circle([0.0, 14.0], 14.0, 12, 300.0))
    followers = [bug("submissive", [-5.0 * k, 0.0], 0.0) for k in range(1, 7)]
    return bug_preset_text("submissive conga", [leader] + followers,
                           physics={"follow_gap": 3.0, "linear_friction": 0.25,
                                    "angular_friction": 0.15},
                           gait={"mapping": "smoothstep", "coordination": "tripod"}, seed=5)


def forest():
    """Bugs walking loops along the corridors of a grove of nine trees, each tree pushing them off
    its bark, and two followers falling in behind two of them (with the gap and the friction of
    the conga)."""
    radii = [1.5, 2.0, 1.0, 2.5, 2.0, 1.5, 1.0, 2.0, 1.5]
    trees = [([12.0 * (k % 3 - 1), 12.0 * (k // 3 - 1)], r) for k, r in enumerate(radii)]
    walkers = [
        bug("controlled", [-6.0, -6.0], 0.0, waypoints=[[6.0, -6.0], [6.0, 6.0], [-6.0, 6.0], [-6.0, -6.0]]),
        bug("controlled", [6.0, 18.0], 0.0, waypoints=[[18.0, 18.0], [18.0, 6.0], [6.0, 6.0], [6.0, 18.0]]),
        bug("controlled", [-18.0, -6.0], 0.0,
            waypoints=[[-6.0, -6.0], [-6.0, -18.0], [-18.0, -18.0], [-18.0, -6.0]]),
    ]
    followers = [bug("submissive", [-11.0, -6.0], 0.0), bug("submissive", [1.0, 18.0], 0.0)]
    return bug_preset_text("forest", walkers + followers, trees=trees,
                           physics={"follow_gap": 3.0, "linear_friction": 0.25,
                                    "angular_friction": 0.15},
                           gait={"mapping": "smoothstep", "coordination": "no-neighbour-lift"},
                           seed=11)


def path_walk():
    """Your bug walking a closed path of four key poses joined by a polytwist (the lecture's 2D
    polyscrew): two straights, where the heading stays and the twist is a translation, and two
    half-turns, each a twist about the centre of a semicircle of radius 8, so the track is a
    stadium. The path's target moves at 0.15 a frame, slower than the guide (0.2), so the bug
    keeps up; two followers fall in behind it (with the conga's gap and friction), and two idle
    bugs stand by the track, one inside it and one outside, close enough to be nudged aside as
    the line passes."""
    track = ([[-10.0, -8.0, 0.0], [10.0, -8.0, 0.0], [10.0, 8.0, 180.0], [-10.0, 8.0, 180.0]],
             True, 0.15)
    walker = bug("controlled", [-11.0, -8.0], 0.0, path=track)
    followers = [bug("submissive", [-11.0 - 5.0 * k, -8.0], 0.0) for k in (1, 2)]
    idle = [bug("idle", [0.0, -4.5], 90.0), bug("idle", [4.0, -11.5], 200.0)]
    return bug_preset_text("path walk", [walker] + followers + idle,
                           physics={"follow_gap": 3.0, "linear_friction": 0.25,
                                    "angular_friction": 0.15},
                           gait={"mapping": "smoothstep", "coordination": "tripod"}, seed=13)


# [Objects and obstacles] The bunny of presets/meshes/bunny.obj (scripts/make-meshes.py) and the
# shapes of docs/presets.md, "Objects and obstacles".

def load_make_meshes():
    """scripts/make-meshes.py as a module: the bunny's vertices for the clearance check."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "make_meshes", os.path.join(ROOT, "scripts", "make-meshes.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def obstacle(shape, position, rotation=(0.0, 0.0, 0.0, 1.0)):
    """An obstacle as a save writes it: the shape's fields, then position and rotation."""
    entry = dict(shape)
    entry["position"] = [float(c) for c in position]
    entry["rotation"] = clean(normalize(list(rotation)))
    return entry


def box(sx, sy, sz):
    return {"shape": "box", "size": [float(sx), float(sy), float(sz)]}


def sphere(radius):
    return {"shape": "sphere", "radius": float(radius)}


def motion_document(name, poses, obj, obstacles, scheme, levels=4):
    """A motion preset with an object and a scene, as core/preset writes it: the motion fields
    in order, the object last among them, then the scene."""
    motion = {"keyposes": poses, "closed": False, "interpolation": "screw", "scheme": scheme,
              "levels": levels, "object": obj}
    document = {"format": "motionlab-preset", "version": 1, "name": name, "motion": motion,
                "scene": {"obstacles": obstacles}}
    return readable(document) + "\n"


def flying_bunny():
    """After the lecture's flying bunny: the bunny flies a smoothed motion (B-spline subdivision
    of six key poses) among two spheres and three boxes over a floor, climbing, banking and
    diving between them without touching any. check_clearance() measures how near it comes."""
    attitudes = [  # position, (heading, pitch, roll) in degrees
        ([-7.0, 1.0, 0.0], (90.0, 0.0, 0.0)),
        ([-3.5, 2.6, -0.6], (80.0, 20.0, -30.0)),
        ([0.0, 1.2, 1.4], (100.0, -10.0, 20.0)),
        ([3.2, 1.6, -1.2], (60.0, 10.0, -40.0)),
        ([6.5, 2.2, 1.0], (110.0, 0.0, 30.0)),
        ([9.5, 1.0, 0.0], (90.0, -10.0, 0.0)),
    ]
    poses = [key_pose(p, aircraft_rotation(*a)) for p, a in attitudes]
    obstacles = [
        obstacle(box(20.0, 0.4, 8.0), [1.0, -0.8, 0.0]),  # the floor
        obstacle(sphere(1.0), [-3.5, 1.0, 2.2]),
        obstacle(box(1.4, 3.0, 1.4), [0.0, 1.3, -2.0], axis_angle([0.0, 1.0, 0.0], 30.0)),
        obstacle(sphere(0.8), [3.0, 3.6, 0.8]),
        obstacle(box(1.0, 1.0, 1.0), [6.2, 0.4, -1.4], axis_angle([1.0, 1.0, 0.0], 45.0)),
    ]
    return motion_document("flying bunny", poses, {"mesh": "meshes/bunny.obj"}, obstacles,
                           scheme="bspline")


def contact_box():
    """A unit box screwing into a wall: a quarter turn about the Z axis while it moves 6 along
    it, from z = -4 to z = 2, towards a 6 x 6 x 0.5 wall box centred on the origin. The box
    starts tilted (20 degrees about Y after 30 about X), and a turn about Z changes no corner's
    height along Z, so the corner farthest along +Z (m = 0.8128 ahead of the centre) leads all
    the way and alone meets the wall's back face (z = -0.25) when the centre is at -0.25 - m:
    at u = (3.75 - m) / 6 = 0.4895, a vertex-face first contact in the motion's middle third."""
    tilt = multiply(axis_angle([0.0, 1.0, 0.0], 20.0), axis_angle([1.0, 0.0, 0.0], 30.0))
    poses = [key_pose([0.0, 0.0, -4.0], tilt),
             key_pose([0.0, 0.0, 2.0], multiply(axis_angle([0.0, 0.0, 1.0], 90.0), tilt))]
    obstacles = [obstacle(box(6.0, 6.0, 0.5), [0.0, 0.0, 0.0])]
    return motion_document("contact box", poses, box(1.0, 1.0, 1.0), obstacles,
                           scheme="polyscrew")


def box_distance(point, entry):
    """The distance from point to the obstacle box entry (negative inside)."""
    q = entry["rotation"]
    local = rotate([-q[0], -q[1], -q[2], q[3]], [a - b for a, b in zip(point, entry["position"])])
    excess = [abs(c) - s / 2.0 for c, s in zip(local, entry["size"])]
    outside = math.sqrt(sum(max(e, 0.0) ** 2 for e in excess))
    return outside if outside > 0.0 else max(excess)


def obstacle_distance(point, entry):
    """The distance from point to the obstacle: to a box exactly, to a sphere's icosphere at
    least its distance to the true sphere (the icosphere lies inside it)."""
    if entry["shape"] == "sphere":
        return math.dist(point, entry["position"]) - entry["radius"]
    return box_distance(point, entry)


def check_clearance(file_name, least):
    """Samples the preset's motion densely with motionlab-cli eval (the motion exactly as the
    program computes it; $MOTIONLAB_CLI or build/release/app/motionlab-cli) and asserts that the
    bunny stays at least `least` from every obstacle: the least distance of a vertex, less the
    longest bunny edge (every point of a triangle is that near one of its vertices) and the
    farthest a vertex moves between two samples. Skipped, with a note, without the CLI."""
    import json as json_module
    import subprocess
    cli = os.environ.get("MOTIONLAB_CLI",
                         os.path.join(ROOT, "build", "release", "app", "motionlab-cli"))
    if not os.path.exists(cli):
        print(f"  clearance of {file_name} not checked: no motionlab-cli at {cli}")
        return
    path = os.path.join(ROOT, "presets", file_name)
    with open(path, encoding="utf-8") as f:
        preset = json_module.load(f)
    output = subprocess.run([cli, "eval", path, "--samples", "1001"], check=True,
                            capture_output=True, text=True).stdout
    samples = json_module.loads(output)["samples"]
    parts = load_make_meshes().bunny_parts()
    vertices = [v for _, vs, _ in parts for v in vs]
    longest = max(math.dist(vs[t[k]], vs[t[(k + 1) % 3]])
                  for _, vs, ts in parts for t in ts for k in range(3))
    nearest, moved, previous = math.inf, 0.0, None
    for sample in samples:
        placed = [[a + b for a, b in zip(rotate(sample["rotation"], v), sample["position"])]
                  for v in vertices]
        for entry in preset["scene"]["obstacles"]:
            nearest = min(nearest, min(obstacle_distance(p, entry) for p in placed))
        if previous is not None:
            moved = max(moved, max(math.dist(a, b) for a, b in zip(placed, previous)))
        previous = placed
    clearance = nearest - longest - moved
    print(f"  {file_name}: nearest vertex {nearest:.3f}, longest edge {longest:.3f}, "
          f"step {moved:.3f}: clearance at least {clearance:.3f}")
    assert clearance >= least, f"{file_name}: the bunny comes within {clearance:.3f}"


# [Twister] The space warp of docs/twister.md: a mesh and the handles that warp it.

def twister_handle(grab, pose, radius, grab_rotation=(0.0, 0.0, 0.0, 1.0),
                   rotation=(0.0, 0.0, 0.0, 1.0)):
    """A handle as a save writes it: its grab pose, its current pose, its radius."""
    return {"grab": {"position": [float(c) for c in grab],
                     "rotation": clean(normalize(list(grab_rotation)))},
            "pose": {"position": [float(c) for c in pose],
                     "rotation": clean(normalize(list(rotation)))},
            "radius": float(radius)}


def twister_document(name, mesh, handles):
    document = {"format": "motionlab-preset", "version": 1, "name": name,
                "twister": {"mesh": mesh, "handles": handles}}
    return readable(document) + "\n"


def twister_bar():
    """The bar of presets/meshes/bar.obj (4 long along X, 0.4 thick, 80 segments along its
    length) bent into a bow by two handles at the centres of its end faces, each turned 30
    degrees about Z (the left end clockwise, the right end anticlockwise) and moved to where the
    ends of an arc of length 4 and 60 degrees would be: x = +-R sin 30, y = R (1 - cos 30) with
    R = 4 / (pi / 3). Each radius, 4, reaches the far end, so the whole bar bends."""
    radius = 4.0 / (math.pi / 3.0)
    x = round(radius * math.sin(math.radians(30.0)), 3)
    y = round(radius * (1.0 - math.cos(math.radians(30.0))), 3)
    handles = [
        twister_handle([-2.0, 0.0, 0.0], [-x, y, 0.0], 4.0,
                       rotation=axis_angle([0.0, 0.0, 1.0], -30.0)),
        twister_handle([2.0, 0.0, 0.0], [x, y, 0.0], 4.0,
                       rotation=axis_angle([0.0, 0.0, 1.0], 30.0)),
    ]
    return twister_document("twister bar", {"mesh": "meshes/bar.obj"}, handles)


def twister_spork():
    """After the paper's sphere turned into a spork: a unit sphere (subdivision 5, 10,242
    vertices) whose top is grabbed at its pole and pulled up 1.5 while it turns a quarter turn
    about the pulling direction, drawing out a twisted lobe; a second handle at the bottom pole
    holds (its pose is its grab pose), so the lower half stays put."""
    handles = [
        twister_handle([0.0, 1.0, 0.0], [0.0, 2.5, 0.0], 1.4,
                       rotation=axis_angle([0.0, 1.0, 0.0], 90.0)),
        twister_handle([0.0, -1.0, 0.0], [0.0, -1.0, 0.0], 1.4),
    ]
    return twister_document("twister spork", {"shape": "sphere", "radius": 1.0,
                                              "subdivision": 5}, handles)


def main():
    presets = {
        "default.json": preset_text("screws", default_motion()),
        "two-poses.json": preset_text("two poses", two_poses_motion()),
        "flying-path.json": preset_text("flying path", flying_path_motion()),
        "flying-loop.json": preset_text("flying loop", flying_loop_motion(), closed=True,
                                        scheme="bspline", levels=4),
        "screwbender.json": preset_text("screwbender", screwbender_motion(), scheme="jarek",
                                        levels=4),
        # The lecture's comparison: the same control poses with a 4-point trajectory and
        # linear (slerp) rotation instead of screws.
        "compare-decoupled.json": preset_text("4-point trajectory and linear rotation",
                                              screwbender_motion(), interpolation="decoupled",
                                              scheme="fourpoint", levels=4),
        # Walking bugs (docs/bugs.md): only a bugs section each.
        "sumo-ring.json": sumo_ring(),
        "sumo-brawl.json": sumo_brawl(),
        "aggressive.json": aggressive(),
        "submissive-conga.json": submissive_conga(),
        "forest.json": forest(),
        "path-walk.json": path_walk(),
        # Objects and obstacles (docs/presets.md): the bunny's flight and a first contact.
        "flying-bunny.json": flying_bunny(),
        "contact-box.json": contact_box(),
        # Twister (docs/twister.md): a bar bent and a sphere twisted.
        "twister-bar.json": twister_bar(),
        "twister-spork.json": twister_spork(),
    }
    folder = os.path.join(ROOT, "presets")
    os.makedirs(folder, exist_ok=True)
    for file_name, text in presets.items():
        json.loads(text)  # well-formed
        with open(os.path.join(folder, file_name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        print(os.path.join("presets", file_name))
    check_clearance("flying-bunny.json", 0.2)


if __name__ == "__main__":
    main()
