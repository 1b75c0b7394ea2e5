#!/usr/bin/env python3
"""How steadily the feature lines move: a slow turntable of welded Wuson (issue 23's target, issue 25
item 7), its line ink frame to frame, per line kind.

The camera orbits the model's target about the up axis by STEP degrees a frame (0.5 by default,
12 frames); every frame is traced once with every line kind this build of the module knows, and
its line passes (`line` and `line.<kind>`, strength 0 to 1) are summed into that frame's ink. A
line that pops in or out between frames shows as a kink in the ink's curve, so the figure is the
largest relative second difference over the sequence,

    max over k of |ink[k-1] - 2 ink[k] + ink[k+1]| / ink[k],

printed per kind with its frame (the target: <= 1 % for every kind). A smooth motion's ink
changes smoothly, its second difference nearly zero whatever the ink's slope.

    PYTHONPATH=BUILD/python python3 tracer/bench/line_flicker.py [--mesh FILE] [--frames 12]
        [--step 0.5] [--size 960x540] [--kinds outline,crease,...] [--threads 0] [--csv FILE]
        [--limit PERCENT]

With --limit it exits 1 when some channel's figure is above PERCENT (the issue's 1), naming them.

Needs NumPy and the celray module; the scene (the mesh welded, `weld: true`) is written to a
temporary folder. Deterministic: the same figures for any thread count.
"""

import argparse
import csv
import json
import math
import os
import sys
import tempfile

import numpy as np

import celray

WUSON = "/usr/share/assimp/models/OBJ/WusonOBJ.obj"
# Every kind a LineStyle may name in some build; the ones this build refuses are left out.
CANDIDATE_KINDS = ("outline", "contour", "crease", "depth", "material")
# Wuson seen from its front three-quarter (the Freestyle comparison's camera).
EYE, TARGET, UP, FOVY = (1.45, 1.35, -2.45), (0.0, 0.65, -0.15), (0.0, 1.0, 0.0), 45.0


def known_kinds():
    """The line kinds this celray module accepts, in CANDIDATE_KINDS' order."""
    kinds = []
    for kind in CANDIDATE_KINDS:
        try:
            celray.LineStyle(kinds=[kind])
        except (celray.Error, ValueError):
            continue
        kinds.append(kind)
    return kinds


def orbit(eye, target, up, degrees):
    """The eye turned about the axis through target along up by `degrees` (right-handed)."""
    axis = np.asarray(up, dtype=np.float64)
    axis /= np.linalg.norm(axis)
    offset = np.asarray(eye, dtype=np.float64) - np.asarray(target, dtype=np.float64)
    angle = math.radians(degrees)
    # Rodrigues' rotation of the offset about the axis.
    turned = (offset * math.cos(angle) + np.cross(axis, offset) * math.sin(angle)
              + axis * np.dot(axis, offset) * (1.0 - math.cos(angle)))
    return tuple(np.asarray(target) + turned)


def scene_file(mesh, width, height, kinds, folder):
    """A scene file of the welded mesh in a plain white material, lines of `kinds` at 2 px."""
    scene = {
        "image": {"width": width, "height": height, "background": [1, 1, 1]},
        "camera": {"eye": list(EYE), "target": list(TARGET), "up": list(UP), "fovy": FOVY,
                   "near": 0.3, "far": 20},
        "light": {"position": [3, 5, -6, 1]},
        "objects": [{"name": "model", "mesh": os.path.abspath(mesh), "weld": True,
                     "material": {"ambientColor": [1, 1, 1], "diffuseColor": [1, 1, 1]}}],
        "lines": {"width": 2.0, "kinds": kinds},
    }
    path = os.path.join(folder, "turntable.json")
    with open(path, "w") as out:
        json.dump(scene, out)
    return path


def frame_inks(scene, frames, step, threads):
    """{channel: [ink of frame 0, 1, ...]} for the line channels: `line` and `line.<kind>`."""
    inks = {}
    for frame in range(frames):
        eye = orbit(EYE, TARGET, UP, step * frame)
        scene.camera = celray.Camera(eye=eye, target=TARGET, up=UP, fovy=FOVY, near=0.3, far=20)
        passes = celray.render_passes(scene, threads=threads, aovs=["line"])
        for channel, plane in passes.items():
            if channel == "line" or channel.startswith("line."):
                inks.setdefault(channel, []).append(float(np.asarray(plane, dtype=np.float64).sum()))
    return inks


def largest_second_difference(ink):
    """(the largest |ink[k-1] - 2 ink[k] + ink[k+1]| / ink[k], its frame k); (0, None) when the
    sequence is too short or has no ink (a perfectly smooth one gives 0 and its first frame)."""
    best, where = 0.0, None
    for k in range(1, len(ink) - 1):
        if ink[k] <= 0.0:
            continue
        relative = abs(ink[k - 1] - 2.0 * ink[k] + ink[k + 1]) / ink[k]
        if where is None or relative > best:
            best, where = relative, k
    return best, where


def arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default=WUSON, help="the model (default: assimp's Wuson OBJ)")
    parser.add_argument("--frames", type=int, default=12)
    parser.add_argument("--step", type=float, default=0.5, help="degrees the camera turns a frame")
    parser.add_argument("--size", default="960x540", help="WIDTHxHEIGHT")
    parser.add_argument("--kinds", help="comma-separated line kinds (default: every kind the module knows)")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--csv", help="also write every frame's ink per channel to this CSV file")
    parser.add_argument("--limit", type=float, help="exit 1 when a channel's figure is above this many percent")
    options = parser.parse_args()
    if options.frames < 3:
        parser.error("--frames: at least 3 (a second difference needs three frames)")
    return options


def main():
    options = arguments()
    if not os.path.exists(options.mesh):
        sys.exit(f"line_flicker.py: {options.mesh}: not found (Debian's assimp-testmodels has Wuson)")
    width, height = (int(v) for v in options.size.lower().split("x"))
    kinds = options.kinds.split(",") if options.kinds else known_kinds()
    try:
        with tempfile.TemporaryDirectory(prefix="celray-flicker-") as folder:
            scene = celray.load_scene(scene_file(options.mesh, width, height, kinds, folder))
            inks = frame_inks(scene, options.frames, options.step, options.threads)
    except celray.Error as error:  # a bad kind, an unreadable mesh: celray's own one line
        sys.exit(f"line_flicker.py: {error}")
    print(f"{os.path.basename(options.mesh)} welded, {width}x{height}, {options.frames} frames "
          f"turning {options.step:g} degrees a frame, kinds {','.join(kinds)}")
    print(f"{'channel':<16} {'mean ink':>12} {'largest 2nd diff':>17}  frame")
    over = []
    for channel in sorted(inks, key=lambda c: (c != "line", c)):
        ink = inks[channel]
        worst, frame = largest_second_difference(ink)
        print(f"{channel:<16} {np.mean(ink):12.1f} {100.0 * worst:16.2f} %  {frame if frame is not None else '-'}")
        if options.limit is not None and 100.0 * worst > options.limit:
            over.append(f"{channel} {100.0 * worst:.2f} %")
    if options.csv:
        channels = sorted(inks)
        with open(options.csv, "w", newline="") as out:
            writer = csv.writer(out)
            writer.writerow(["frame", "degrees"] + channels)
            for frame in range(options.frames):
                writer.writerow([frame, options.step * frame] + [f"{inks[c][frame]:.3f}" for c in channels])
    if over:
        sys.exit(f"line_flicker.py: above {options.limit:g} %: " + ", ".join(over))


if __name__ == "__main__":
    main()
