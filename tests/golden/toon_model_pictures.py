#!/usr/bin/env python3
"""Renders the pictures of the general toon model with the celray in BUILD_DIR:
  scenes/images/presets.png      every preset on scenes/default.json, side by side (the README's)
  scenes/images/toon_model.png   one sphere per option of the toon block (scenes/README.md's sheet)
Standard library only: PNGs are decoded and tiled here (8-bit RGB, as celray writes them).
usage: tests/golden/toon_model_pictures.py BUILD_DIR"""
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def read_png(path):
    data = open(path, "rb").read()
    pos, chunks = 8, []
    width = height = 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise SystemExit(f"{path}: expected 8-bit RGB or RGBA")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + length
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1: line[i] = (line[i] + a) & 255
            elif kind == 2: line[i] = (line[i] + b) & 255
            elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line[x * channels + k] for x in range(width) for k in range(3)) if channels == 4 else bytes(line))
        previous = line
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + row for row in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    tmp = path + ".tmp"
    open(tmp, "wb").write(png)
    os.replace(tmp, path)


def tile(paths, out, gap=4):
    images = [read_png(p) for p in paths]
    height = max(h for _, h, _ in images)
    width = sum(w for w, _, _ in images) + gap * (len(images) - 1)
    rows = []
    for y in range(height):
        row = b""
        for n, (w, h, r) in enumerate(images):
            row += r[y] if y < h else b"\xff" * (3 * w)
            if n + 1 < len(images):
                row += b"\xff" * (3 * gap)
        rows.append(row)
    write_png(out, width, height, rows)


SPHERE_OPTIONS = [
    ("bands", {"bands": [{"above": 0, "level": 0.2}, {"above": 0.4, "level": 0.6}, {"above": 0.8, "level": 1.0}]}),
    ("softness", {"bands": [{"above": 0, "level": 0.2}, {"above": 0.4, "level": 0.6}, {"above": 0.8, "level": 1.0}], "softness": 0.2}),
    ("ramp", {"ramp": "RAMP"}),
    ("shadowTint", {"bands": [{"above": 0, "level": 1}, {"above": 0.4, "level": 1}], "shadowTint": [0.4, 0.4, 0.7]}),
    ("highlight", {"bands": [{"above": 0, "level": 0.3}, {"above": 0.4, "level": 0.8}], "highlight": {"threshold": 0.95, "color": [1, 1, 1]}}),
    ("rim", {"bands": [{"above": 0, "level": 0.3}, {"above": 0.4, "level": 0.8}], "rim": {"threshold": 0.35, "width": 0.05, "color": [1, 0.9, 0.5]}}),
    ("light color", {"bands": [{"above": 0, "level": 0.3}, {"above": 0.4, "level": 1.0}]}),
]


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    celray = os.path.join(os.path.abspath(sys.argv[1]), "tracer", "cli", "celray")
    images = os.path.join(root, "scenes", "images")
    with tempfile.TemporaryDirectory() as work:
        shots = []
        for preset in ["seed", "point", "cel", "soft"]:
            shots.append(os.path.join(work, preset + ".png"))
            subprocess.run([celray, "render", os.path.join(root, "scenes", "default.json"), "--preset", preset, "--size", "480x270",
                            "-o", shots[-1]], check=True)
        tile(shots, os.path.join(images, "presets.png"))
        ramp = os.path.join(work, "ramp.png")
        write_png(ramp, 4, 1, [bytes([40, 30, 60, 120, 90, 110, 200, 170, 140, 255, 250, 235])])
        shots = []
        for n, (name, toon) in enumerate(SPHERE_OPTIONS):
            toon = json.loads(json.dumps(toon).replace("RAMP", ramp))
            toon.update({"preset": "point"})
            scene = {"image": {"width": 200, "height": 200, "background": [1, 1, 1]},
                     "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fovy": 35},
                     "light": {"position": [2, 3, 4, 1], "color": [1, 0.75, 0.5] if name == "light color" else [1, 1, 1]},
                     "toon": toon, "objects": [{"mesh": os.path.join(root, "scenes", "meshes", "sphere.ply"),
                                                "material": {"ambientColor": [0.05, 0.05, 0.05], "diffuseColor": [0.3, 0.55, 0.9]}}]}
            path = os.path.join(work, f"sphere{n}.json")
            json.dump(scene, open(path, "w"))
            shots.append(os.path.join(work, f"sphere{n}.png"))
            subprocess.run([celray, "render", path, "-o", shots[-1]], check=True)
        tile(shots, os.path.join(images, "toon_model.png"))


if __name__ == "__main__":
    main()
