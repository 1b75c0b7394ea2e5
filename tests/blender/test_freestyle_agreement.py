"""celray's line art against Blender's Freestyle (issue 23 item 7), as a test and a measurement.

Welded Wuson and the Stanford bunny are drawn twice from the same camera: by Freestyle (visible
silhouette, border, contour and external contour, black, LINE_WIDTH pixels: freestyle_render.py)
and by celray (the line pass of the kinds given, the same width, the mesh welded). The camera is
given once as celray's eye / target / up / fovy; Blender's camera is built from it, and celray
renders with the matrices the add-on reads off that Blender camera (camera_export), after checking
they are celray's own for those numbers. Each drawing's line pixels are compared within 2 px
(line_agreement.py): recall (Freestyle's pixels celray finds) and precision (the reverse) are
printed, held to the floors given, and the pair pictures (celray | Freestyle | overlay) written.
`--models scan` draws a scan-like noisy blob the script makes (scan_mesh) the same way, celray
under `cel`'s defaults (its own kinds and minLength; --kinds does not apply).

    blender -b --factory-startup --python-use-system-env --python-exit-code 1 \\
        --python tests/blender/test_freestyle_agreement.py -- --out DIR \\
        [--kinds outline,contour] [--depth-threshold T] [--min-recall R] [--min-precision P]

with the celray module on PYTHONPATH (CTest: Blender.FreestyleAgreement).
"""

import argparse
import json
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import blender_support as support  # noqa: E402
import freestyle_render  # noqa: E402
import line_agreement  # noqa: E402

support.use_module_path()
import celray  # noqa: E402

try:
    from celray_toon import camera_export
except ImportError:  # run without the add-on enabled: the same module from the source tree
    sys.path.insert(0, os.path.join(here, "..", "..", "tracer", "blender"))
    from celray_toon import camera_export

REPOSITORY = os.path.normpath(os.path.join(here, "..", ".."))
LINE_WIDTH = 2.0   # pixels, both renderers
TOLERANCE = 2.0    # pixels, the issue's

WUSON = "/usr/share/assimp/models/OBJ/WusonOBJ.obj"
BUNNY = os.path.join(REPOSITORY, "scenes", "meshes", "bunny.ply")
# Two views of each: one from above at three-quarters (as celray's framing of the bare mesh looks),
# one low from the other side, where Wuson's legs, chin and horns fold over themselves.
# near and far enclose the model with a margin.
MODELS = {
    "wuson": dict(mesh=WUSON, camera=dict(eye=(1.45, 1.35, -2.45), target=(0.0, 0.65, -0.15), up=(0.0, 1.0, 0.0),
                                          fovy=45.0, near=0.5, far=10.0)),
    "wuson_low": dict(mesh=WUSON, camera=dict(eye=(-2.3, 0.45, -1.9), target=(0.0, 0.6, -0.25), up=(0.0, 1.0, 0.0),
                                              fovy=45.0, near=0.5, far=10.0)),
    "bunny": dict(mesh=BUNNY, camera=dict(eye=(9.2, 11.2, 11.4), target=(-0.66, 4.3, 0.41), up=(0.0, 1.0, 0.0),
                                          fovy=45.0, near=5.0, far=50.0)),
    "bunny_low": dict(mesh=BUNNY, camera=dict(eye=(-14.5, 3.5, -10.5), target=(0.0, 4.9, 0.0), up=(0.0, 1.0, 0.0),
                                              fovy=45.0, near=5.0, far=50.0)),
    # A scan (scan_mesh: 82k triangles of noise) drawn by celray under `cel`'s defaults (its line
    # kinds, minLength): the picture of what a noisy surface gives beside Freestyle's lines.
    "scan": dict(mesh="scan", preset="cel", camera=dict(eye=(1.6, 1.3, 2.6), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0),
                                                         fovy=45.0, near=0.5, far=10.0)),
}
MEASURED = ("wuson", "wuson_low", "bunny", "bunny_low")  # the views held to the floors by default


def scan_mesh(path, levels=6, noise=0.004, seed=23):
    """A scan-like blob as an OBJ file: an icosphere of `levels` subdivisions (20 * 4^levels
    triangles, shared midpoints) with a few lumps of low frequency and, at every vertex, a random
    change of radius of up to `noise` (a scanner's noise), the same for any run. Written once."""
    if os.path.exists(path):
        return path
    g = (1.0 + 5.0 ** 0.5) / 2.0
    points = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g), (0, -1, -g), (0, 1, -g),
              (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    points = [np.asarray(p, dtype=np.float64) / np.linalg.norm(p) for p in points]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
                 (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
                 (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        midpoints = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoints:
                m = points[a] + points[b]
                midpoints[key] = len(points)
                points.append(m / np.linalg.norm(m))
            return midpoints[key]

        finer = []
        for a, b, c in triangles:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        triangles = finer
    unit = np.asarray(points)
    x, y, z = unit[:, 0], unit[:, 1], unit[:, 2]
    lumps = 1.0 + 0.12 * np.sin(3.0 * x + 1.0) * np.cos(2.0 * y) + 0.08 * np.sin(4.0 * z + 2.0 * x)
    noisy = lumps * (1.0 + np.random.default_rng(seed).uniform(-noise, noise, len(unit)))
    positions = unit * noisy[:, None] * np.array([1.0, 0.8, 0.9])
    with open(path, "w") as out:
        out.write("# a scan-like noisy blob (test_freestyle_agreement.py)\n")
        out.writelines(f"v {p[0]:.7f} {p[1]:.7f} {p[2]:.7f}\n" for p in positions)
        out.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in triangles)
    return path


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="test_freestyle_agreement.py", description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=support.temporary_path("freestyle"),
                        help="folder for the pair pictures (default: a temporary one)")
    parser.add_argument("--kinds", default="outline,depth", help="celray's line kinds, comma-separated")
    parser.add_argument("--depth-threshold", type=float, default=0.005, help="celray's depthThreshold")
    parser.add_argument("--size", default="480x360", help="WIDTHxHEIGHT of both renders")
    parser.add_argument("--min-recall", type=float, default=0.0, help="the lowest recall that passes, each model")
    parser.add_argument("--min-precision", type=float, default=0.0, help="the lowest precision that passes")
    parser.add_argument("--models", default=",".join(MEASURED), help="which of " + ", ".join(MODELS))
    return parser.parse_args(argv)


def check_camera_agrees(blender_camera, camera, width, height):
    """The matrices the add-on reads off Blender's camera, and celray's own for the same numbers,
    are the same camera (to float precision): the two renderers see the same view."""
    import bpy
    view, projection = camera_export.camera_matrices(bpy.context.evaluated_depsgraph_get(),
                                                     blender_camera, width, height)
    own = celray.Camera(**camera)
    for name, ours, theirs in (("view", np.asarray(own.view()), view),
                               ("projection", np.asarray(own.projection(width, height)), projection)):
        error = float(np.abs(ours - theirs).max())
        support.check(error < 1e-5, f"the {name} matrices differ by {error}:\ncelray\n{ours}\nblender\n{theirs}")
    return celray.Camera.from_matrices(view, projection)


def celray_ink(name, mesh, camera, width, height, kinds, depth_threshold, preset=None):
    """celray's line pass (0 to 1, float32 (H, W)) of the welded mesh seen by `camera`; under a
    `preset`, its own line kinds and settings at LINE_WIDTH."""
    scene_file = {
        "image": {"width": width, "height": height, "background": [1, 1, 1]},
        "camera": {"eye": [0, 0, 1], "target": [0, 0, 0]},  # replaced by the Blender camera's matrices
        "light": {"position": [3, 5, 6, 1]},
        "objects": [{"name": name, "mesh": mesh, "weld": True,
                     "material": {"ambientColor": [1, 1, 1], "diffuseColor": [1, 1, 1]}}],
        "lines": {"width": LINE_WIDTH, "kinds": kinds, "depthThreshold": depth_threshold},
    }
    if preset:
        scene_file["toon"] = {"preset": preset}
        scene_file["lines"] = {"width": LINE_WIDTH}
    path = support.temporary_path(name + ".json")
    with open(path, "w") as out:
        json.dump(scene_file, out)
    scene = celray.load_scene(path)
    scene.camera = camera
    passes = celray.render_passes(scene, aovs=["line"])
    return np.asarray(passes["line"], dtype=np.float32)


def measure(name, model, options, width, height):
    mesh = scan_mesh(support.temporary_path("scan.obj")) if model["mesh"] == "scan" else model["mesh"]
    support.check(os.path.exists(mesh), f"{mesh}: not found (Debian's assimp-testmodels has Wuson)")
    exr = support.temporary_path(name + "_freestyle.exr")
    reference_ink, blender_camera = freestyle_render.freestyle_ink(mesh, model["camera"], width, height, LINE_WIDTH, exr)
    camera = check_camera_agrees(blender_camera, model["camera"], width, height)
    candidate_ink = celray_ink(name, mesh, camera, width, height, options.kinds.split(","),
                               options.depth_threshold, model.get("preset"))
    agreement = line_agreement.Agreement(line_agreement.line_pixels(candidate_ink),
                                         line_agreement.line_pixels(reference_ink), TOLERANCE)
    # Each drawing must have drawn the model, or the figures mean nothing.
    for who, count in (("Freestyle", agreement.reference_count), ("celray", agreement.candidate_count)):
        support.check(count > 500, f"{name}: {who} drew only {count} line pixels")
    picture = line_agreement.pair_picture(candidate_ink, reference_ink, agreement)
    os.makedirs(options.out, exist_ok=True)
    path = os.path.join(options.out, f"freestyle_{name}.png")
    celray.write_image(picture, path)
    drawn = model["preset"] + "'s defaults" if model.get("preset") else options.kinds
    print(f"{name}: celray {drawn} vs Freestyle within {TOLERANCE:g} px: {agreement.summary()}; "
          f"pair picture {path}")
    return agreement


def main():
    options = arguments()
    width, height = (int(v) for v in options.size.lower().split("x"))
    failures = []
    for name in options.models.split(","):
        agreement = measure(name, MODELS[name], options, width, height)
        if agreement.recall < options.min_recall:
            failures.append(f"{name}: recall {agreement.recall:.3f} under {options.min_recall}")
        if agreement.precision < options.min_precision:
            failures.append(f"{name}: precision {agreement.precision:.3f} under {options.min_precision}")
    support.check(not failures, "; ".join(failures))


main()
