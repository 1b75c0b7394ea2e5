#!/usr/bin/env python3
"""Renders the pictures of the output options with the celray in BUILD_DIR:
  scenes/images/filters.png   a corner of scenes/default.json (seed look), 6x enlarged, under each
                              reconstruction filter (scenes/README.md, "Reconstruction filters")
  scenes/images/passes.png    every render pass of scenes/default.json with --alpha, lines and
                              shadows, laid out by the passes_sheet example (tracer/cli/README.md, "Render passes")
Standard library only; PNG reading and writing are toon_model_pictures.py's.
usage: tests/golden/output_pictures.py BUILD_DIR"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from toon_model_pictures import read_png, write_png, tile  # noqa: E402

# (label, celray render options): the filters scenes/README.md describes, at 4x4 samples, and the
# one-sample image for contrast.
FILTERS = [
    ("1 sample", ["--samples", "1"]),
    ("box", ["--samples", "4"]),
    ("gaussian:2", ["--samples", "4", "--filter", "gaussian:2"]),
    ("blackman-harris:3", ["--samples", "4", "--filter", "blackman-harris:3"]),
]
# The crop: the sphere's outline, its highlight and the ground's far edge on the default scene at 640x360.
CROP = (330, 104, 64, 64)  # left, top, width, height
ZOOM = 6


def crop_zoom(path, out):
    width, height, rows = read_png(path)
    left, top, w, h = CROP
    if left + w > width or top + h > height:
        raise SystemExit(f"{path}: {width}x{height} is too small for the crop {CROP}")
    zoomed = []
    for y in range(top, top + h):
        line = b"".join(rows[y][3 * x:3 * x + 3] * ZOOM for x in range(left, left + w))
        zoomed.extend([line] * ZOOM)
    write_png(out, w * ZOOM, h * ZOOM, zoomed)


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    build = os.path.abspath(sys.argv[1])
    celray = os.path.join(build, "tracer", "cli", "celray")
    sheet = os.path.join(build, "examples", "passes_sheet")
    images = os.path.join(root, "scenes", "images")
    scene = os.path.join(root, "scenes", "default.json")
    with tempfile.TemporaryDirectory() as work:
        crops = []
        for n, (_, options) in enumerate(FILTERS):
            full = os.path.join(work, f"filter{n}.png")
            subprocess.run([celray, "render", scene, "--size", "640x360", *options, "-o", full], check=True)
            crops.append(os.path.join(work, f"crop{n}.png"))
            crop_zoom(full, crops[-1])
        tile(crops, os.path.join(images, "filters.png"), gap=6)

        passes = os.path.join(work, "passes.exr")
        subprocess.run([celray, "render", scene, "--size", "320x180", "--alpha", "--lines", "--shadows", "--samples", "2",
                        "-o", os.path.join(work, "beauty.exr"), "--aov", passes], check=True)
        subprocess.run([sheet, passes, os.path.join(images, "passes.png"), "4"], check=True)


if __name__ == "__main__":
    main()
