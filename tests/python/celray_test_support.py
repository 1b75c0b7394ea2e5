"""What the Python module's tests share: the source tree, the celray program, scratch folders,
meshes written as PLY files (so a scene file can name the same arrays), and image comparisons.

CTest sets CELRAY_SOURCE_DIR, CELRAY_EXE and PYTHONPATH (the built module); tests/python/CMakeLists.txt.
"""
import os
import shutil
import struct
import subprocess
import tempfile
import unittest

import numpy as np

SOURCE_DIR = os.environ.get("CELRAY_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CELRAY_EXE = os.environ.get("CELRAY_EXE", os.path.join(SOURCE_DIR, "build", "tracer", "cli", "celray"))


class ScratchTestCase(unittest.TestCase):
    """A test case with a fresh folder self.tmp, removed afterwards."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="celray-python-test-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def path(self, *names):
        return os.path.join(self.tmp, *names)


def run_celray(*args, cwd=None):
    """Runs the celray program; returns the completed process (stdout and stderr as text)."""
    return subprocess.run([CELRAY_EXE, *args], cwd=cwd, capture_output=True, text=True, check=False)


def uv_sphere(segments=48, rings=24, radius=1.0, center=(0.0, 0.0, 0.0)):
    """A latitude-longitude sphere in float32: positions, exact unit normals, uvs and triangles
    (counter-clockwise from outside), with the poles as single vertices."""
    verts = [(0.0, 1.0, 0.0)]
    uvs = [(0.5, 1.0)]
    for r in range(1, rings):
        theta = np.pi * r / rings
        for s in range(segments):
            phi = 2.0 * np.pi * s / segments
            verts.append((np.sin(theta) * np.cos(phi), np.cos(theta), -np.sin(theta) * np.sin(phi)))
            uvs.append((s / segments, 1.0 - r / rings))
    verts.append((0.0, -1.0, 0.0))
    uvs.append((0.5, 0.0))
    normals = np.array(verts, dtype=np.float64)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    positions = (normals * radius + np.asarray(center, dtype=np.float64)).astype(np.float32)
    last = len(verts) - 1
    ring = lambda r, s: 1 + (r - 1) * segments + (s % segments)
    tris = []
    for s in range(segments):
        tris.append((0, ring(1, s), ring(1, s + 1)))
        tris.append((last, ring(rings - 1, s + 1), ring(rings - 1, s)))
    for r in range(1, rings - 1):
        for s in range(segments):
            a, b, c, d = ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1)
            tris.append((a, b, c))
            tris.append((a, c, d))
    return positions, normals.astype(np.float32), np.array(uvs, dtype=np.float32), np.array(tris, dtype=np.int32)


def write_ply(path, positions, triangles, normals=None, slots=None):
    """A binary little-endian PLY of float32 vertices (and normals) and int faces (and a
    material_index per face): the same numbers a scene file then reads back exactly."""
    positions = np.asarray(positions, dtype="<f4")
    triangles = np.asarray(triangles, dtype="<i4")
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(positions)}",
              "property float x", "property float y", "property float z"]
    columns = [positions]
    if normals is not None:
        header += ["property float nx", "property float ny", "property float nz"]
        columns.append(np.asarray(normals, dtype="<f4"))
    header += [f"element face {len(triangles)}", "property list uchar int vertex_indices"]
    if slots is not None:
        header.append("property int material_index")
    header.append("end_header")
    with open(path, "wb") as out:
        out.write(("\n".join(header) + "\n").encode("ascii"))
        out.write(np.hstack(columns).astype("<f4").tobytes())
        for i, tri in enumerate(triangles):
            out.write(struct.pack("<B3i", 3, *tri))
            if slots is not None:
                out.write(struct.pack("<i", int(slots[i])))


def column_major(matrix):
    """A (4, 4) matrix as the scene file's 16 numbers (column-major, as GLM stores it)."""
    return [float(x) for x in np.asarray(matrix, dtype=np.float64).T.reshape(16)]


def within(a, b, levels):
    """The fraction of pixels whose 8-bit RGB channels differ by at most `levels`."""
    d = np.abs(np.asarray(a, dtype=np.int32)[..., :3] - np.asarray(b, dtype=np.int32)[..., :3]).max(axis=-1)
    return float((d <= levels).mean())
