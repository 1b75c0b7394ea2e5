#!/usr/bin/env python3
"""The README's turntable contact sheet: assimp's Wuson.ply (Debian's assimp-testmodels), welded and
auto-smoothed, seen from a camera that keeps it whole all the way round, under the cel preset with every default line kind, eight frames of a
`--turntable 8` sequence laid out four by two (frame 1, the file's own camera, top left).
Rendered as one sequence, so it is also what a user of `--turntable` gets: frame K of the
sequence is byte for byte frame K alone.
usage: scenes/images/turntable_sheet.py BUILD_DIR"""
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "golden"))
from toon_model_pictures import read_png, write_png  # noqa: E402

MODEL = "/usr/share/assimp/models/PLY/Wuson.ply"
FRAMES, COLUMNS, SIZE, GAP = 8, 4, (240, 200), 4


def grid(paths, out):
    images = [read_png(p) for p in paths]
    w, h = SIZE
    if any((iw, ih) != (w, h) for iw, ih, _ in images):
        raise SystemExit(f"{out}: the frames are not all {w}x{h}")
    rows_of_frames = [images[i:i + COLUMNS] for i in range(0, len(images), COLUMNS)]
    width = COLUMNS * w + (COLUMNS - 1) * GAP
    white_row, gap_cell = b"\xff" * (3 * width), b"\xff" * (3 * GAP)
    rows = []
    for n, frames in enumerate(rows_of_frames):
        if n:
            rows.extend([white_row] * GAP)
        for y in range(h):
            rows.append(gap_cell.join(r[y] for _, _, r in frames))
    write_png(out, width, len(rows), rows)


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    celray = os.path.join(os.path.abspath(sys.argv[1]), "tracer", "cli", "celray")
    with tempfile.TemporaryDirectory() as work:
        pattern = os.path.join(work, "frame.#.png")
        subprocess.run([celray, "render", MODEL, "--size", f"{SIZE[0]}x{SIZE[1]}", "--weld", "--smooth-angle", "30",
                        "--preset", "cel", "--lines", "--samples", "2", "--eye", "2.9,1.65,2.35", "--target", "0,0.7,0", "--turntable", str(FRAMES), "-o", pattern],
                       check=True, stdout=subprocess.DEVNULL)
        grid([pattern.replace("#", str(k)) for k in range(1, FRAMES + 1)], os.path.join(here, "turntable.png"))


if __name__ == "__main__":
    main()
