#!/usr/bin/env python3
"""Writes the bundled textured example's files (no packages beyond Python's own):
scenes/textures/crate.png, a 128x128 8-bit sRGB texture (a framed checker of warm tiles), and
scenes/meshes/textured_box.off, a unit box whose six faces each map the whole texture
(STOFF: each vertex line is "x y z s t", four vertices a face so the corners keep their own s, t).
Run from anywhere: python3 scenes/make_textured_example.py"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 128


def texel(x, y):
    # Rows top first. An 8-pixel dark frame, then 4x4 tiles alternating terracotta and cream,
    # each with a lighter top-left bevel so the filtering has edges of every direction to show.
    if x < 8 or y < 8 or x >= SIZE - 8 or y >= SIZE - 8:
        return (60, 40, 30)
    tx, ty = (x - 8) // 28, (y - 8) // 28
    ix, iy = (x - 8) % 28, (y - 8) % 28
    base = (205, 95, 55) if (tx + ty) % 2 == 0 else (245, 225, 185)
    if ix < 3 or iy < 3:
        return tuple(min(255, c + 30) for c in base)
    if ix >= 25 or iy >= 25:
        return tuple(max(0, c - 45) for c in base)
    return base


def write_png(path, width, height, rows):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(v for px in row for v in px) for row in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"sRGB", b"\x00") + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


# normal, a, b with a x b = normal; corner normal + s a + t b has texture coordinates ((s+1)/2, (t+1)/2).
FACES = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
         ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]


def write_box(path):
    vertices, faces = [], []
    for n, a, b in FACES:
        base = len(vertices)
        for s, t in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [0.5 * (n[k] + s * a[k] + t * b[k]) for k in range(3)]
            vertices.append((p, ((s + 1) / 2, (t + 1) / 2)))
        faces.append((base, base + 1, base + 2, base + 3))
    with open(path, "w") as f:
        f.write("STOFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for p, st in vertices:
            f.write("%g %g %g %g %g\n" % (p[0], p[1], p[2], st[0], st[1]))
        for face in faces:
            f.write("4 %d %d %d %d\n" % face)


if __name__ == "__main__":
    write_png(os.path.join(HERE, "textures", "crate.png"), SIZE, SIZE,
              [[texel(x, y) for x in range(SIZE)] for y in range(SIZE)])
    write_box(os.path.join(HERE, "meshes", "textured_box.off"))
