#!/usr/bin/env python3
"""Writes the sample sessions of sample_data/sessions/ (docs/session-format.md),
the paper's four interaction sequences on scenes of ours:

  prosthesis_fit.jsonl     the cranial plate searched into place on the head CT, camera orbiting
  scalpel_rehearsal.jsonl  the scalpel advancing into the MRI head with its vessels (the paper's Fig. 1)
  fly_through.jsonl        the camera flying into and through the head CT (their F-15 cloud)
  liquid_in_glass.jsonl    liquid rising in a glass with a straw: translucent surfaces inside
                           translucent surfaces (their teapot), camera orbiting

Times are exact multiples of 1/20 s written as decimals; run it again after
editing a scene (each header holds its scene's SHA-256).

    python3 sample_data/sessions/make_sessions.py
"""
import hashlib
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
RATE = 20  # events a second for what moves continuously


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def multiply(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transform(translate, rotate_deg=(0, 0, 0), scale=(1, 1, 1)):
    """translate * Rz * Ry * Rx * scale, as scene/transform.h composes it, row-major."""
    r = multiply(multiply(rotation("z", rotate_deg[2]), rotation("y", rotate_deg[1])), rotation("x", rotate_deg[0]))
    rows = [[round(r[i][j] * scale[j], 9) for j in range(3)] + [round(translate[i], 6)] for i in range(3)]
    return [value for row in rows for value in row] + [0, 0, 0, 1]


def smooth(u):
    """0 to 1 with zero speed at both ends."""
    u = min(max(u, 0.0), 1.0)
    return u * u * (3 - 2 * u)


def lerp(a, b, u):
    return [x + (y - x) * u for x, y in zip(a, b)]


def orbit(center, radius, height, degrees, fov, up=(0, 0, 1)):
    a = math.radians(degrees)
    eye = [center[0] + radius * math.cos(a), center[1] + radius * math.sin(a), center[2] + height]
    return {"eye": [round(v, 6) for v in eye], "center": list(center), "up": list(up), "fov_deg": fov}


def write(name, scene, events):
    scene_path = os.path.join(HERE, scene)
    with open(scene_path, "rb") as handle:
        digest = hashlib.sha256(handle.read()).hexdigest()
    header = {"dovetail_session": 1, "scene": scene, "scene_sha256": digest, "generator": "make_sessions.py"}
    events.sort(key=lambda event: event[0])  # stable: same-time events keep their order
    with open(os.path.join(HERE, name), "w") as out:
        out.write(json.dumps(header) + "\n")
        for tick, change in events:
            out.write(json.dumps({"t": tick / RATE, **change}) + "\n")
    print(f"{name}: {len(events)} events")


def scene_mesh(scene, name):
    """The mesh named `name` of a scene file next to this script."""
    with open(os.path.join(HERE, scene)) as handle:
        return next(mesh for mesh in json.load(handle)["meshes"] if mesh["name"] == name)


def prosthesis_fit():
    # The path ends where the scene places the plate, on the skull defect (read
    # from the scene, so a corrected placement moves the path's end with it);
    # it must end at the scene's rotation too: rotate_deg [0, 90, 0].
    plate = scene_mesh("../scenes/prosthesis_fit.json", "cranial plate")["transform"]
    assert plate["rotate_deg"] == [0, 90, 0], "the search below ends at rotate_deg [0, 90, 0]"
    center = [125, 100, 95]
    placed = list(plate["translate"])
    # The search starts off the head: 62.5 mm out in x, 58 mm back in y, 69 mm up.
    start = [250, placed[1] - 58, 190]
    events = []
    seconds = 8
    for tick in range(seconds * RATE + 1):
        u = tick / (seconds * RATE)
        events.append((tick, {"camera": orbit(center, 470, 200, -30 + 120 * u, 32)}))
        # Searched into place: approach, overshoot and settle, the angle searched too.
        reach = smooth(u / 0.7)
        wobble = math.sin(3 * math.pi * min(u / 0.7, 1)) * (1 - smooth(u / 0.9)) * 12
        position = lerp(start, placed, reach)
        position[2] += wobble
        angles = [wobble * 1.5, 90 - 40 * (1 - reach), 25 * (1 - reach)]
        events.append((tick, {"mesh": "cranial plate", "transform": transform(position, angles)}))
    # The surgeon makes the bone more transparent to check the fit.
    events.append((6 * RATE, {"volume": "head CT (InVesalius Cranium.inv3)", "opacity_scale": 0.6}))
    write("prosthesis_fit.jsonl", "../scenes/prosthesis_fit.json", events)


def scalpel_rehearsal():
    # The scene's scalpel: tip at [30, -30, 50], blade along its local +x (scene/sample_meshes.cpp),
    # so advancing moves the tip along minus its x axis.
    axes = [[0.760286, -0.649028, 0.026983], [-0.228086, -0.305618, -0.924432], [0.608229, 0.696678, -0.380391]]
    blade = [axes[0][0], axes[1][0], axes[2][0]]
    tip = [30.0, -30.0, 50.0]
    events = []
    seconds = 6
    for tick in range(seconds * RATE + 1):
        u = tick / (seconds * RATE)
        depth = -60 + 70 * smooth(u / 0.85)  # from 60 mm out to 10 mm past the scene's pose
        position = [p - depth * b for p, b in zip(tip, blade)]
        matrix = [axes[0][0], axes[0][1], axes[0][2], position[0], axes[1][0], axes[1][1], axes[1][2], position[1],
                  axes[2][0], axes[2][1], axes[2][2], position[2], 0, 0, 0, 1]
        events.append((tick, {"mesh": "scalpel", "transform": [round(v, 6) for v in matrix]}))
        events.append((tick, {"camera": orbit([10, 5, 25], 590, 235, -38 + 20 * u, 32)}))
    write("scalpel_rehearsal.jsonl", "../scenes/scalpel_rehearsal.json", events)


def fly_through():
    # Into the head CT from the front and through it to the back of the skull, then
    # turning round to look back through it.
    start, end = [125, -320, 110], [125, 215, 110]
    events = []
    seconds = 8
    for tick in range(seconds * RATE + 1):
        u = tick / (seconds * RATE)
        eye = lerp(start, end, smooth(u / 0.75))
        turn = math.pi * smooth((u - 0.75) / 0.25)  # 0 (ahead) to pi (back)
        look = [100 * math.sin(turn) + 2 * math.sin(2 * math.pi * u), 100 * math.cos(turn), -5 * math.sin(math.pi * u)]
        center = [e + d for e, d in zip(eye, look)]
        events.append((tick, {"camera": {"eye": [round(v, 6) for v in eye], "center": [round(v, 6) for v in center],
                                         "up": [0, 0, 1], "fov_deg": 50}}))
    write("fly_through.jsonl", "../scenes/prosthesis_fit.json", events)


def liquid_in_glass():
    events = []
    seconds = 6
    for tick in range(seconds * RATE + 1):
        u = tick / (seconds * RATE)
        events.append((tick, {"camera": orbit([32, 32, 30], 140, 60 - 40 * u, -30 + 180 * u, 30)}))
        # The liquid rises from 10 to 40 mm (the cylinder is 30 mm high, centred: scale its height).
        level = 10 + 30 * smooth(u)
        events.append((tick, {"mesh": "liquid", "transform": transform([32, 32, 7 + level / 2], scale=(1, 1, level / 30))}))
    events.append((3 * RATE, {"mesh": "liquid", "color": [0.5, 0.1, 0.6, 0.55]}))
    events.append((4 * RATE, {"mesh": "straw", "transform": transform([30, 34, 40], [10, 25, 0])}))
    write("liquid_in_glass.jsonl", "scenes/liquid_in_glass.json", events)


if __name__ == "__main__":
    prosthesis_fit()
    scalpel_rehearsal()
    fly_through()
    liquid_in_glass()
