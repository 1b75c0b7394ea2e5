"""What the Python module's tests share: the source tree, the celray program, scratch folders,
meshes written as PLY files (so a scene file can name the same arrays), and image comparisons.

CTest sets CELRAY_SOURCE_DIR, CELRAY_EXE and PYTHONPATH (the built module); tests/python/CMakeLists.txt.
"""
import json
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


class TwinScenes(ScratchTestCase):
    """A sphere on a ground quad built twice: in Python (python_scene) and as a scene file
    (scene_file, with the same numbers), each given the same extra settings, so that a setting
    made in Python can be held to the same key in a file. Both name their objects."""

    WIDTH, HEIGHT = 160, 120
    EYE, TARGET, FOVY = (0.4, 1.3, 4.2), (0.0, 0.1, 0.0), 40.0
    LIGHT = (2.5, 4.0, 5.0)
    SPHERE_MATERIAL = dict(diffuse=(0.8, 0.35, 0.2), ambient=(0.1, 0.05, 0.04), shininess=2.5)
    GROUND_MATERIAL = dict(diffuse=(0.6, 0.7, 0.55), ambient=(0.12, 0.14, 0.1), shininess=1.2)

    def setUp(self):
        super().setUp()
        self.sphere = uv_sphere(40, 20, radius=0.8, center=(0.0, 0.25, 0.0))
        self.ground = (np.array([[-2.5, -0.55, -2.5], [2.5, -0.55, -2.5], [2.5, -0.55, 2.5], [-2.5, -0.55, 2.5]], dtype=np.float32),
                       np.array([[0, 2, 1], [0, 3, 2]], dtype=np.int32))
        positions, normals, _, triangles = self.sphere
        write_ply(self.path("sphere.ply"), positions, triangles, normals=normals)
        write_ply(self.path("ground.ply"), *self.ground)

    @staticmethod
    def material_json(m):
        return {"diffuseColor": list(m["diffuse"]), "ambientColor": list(m["ambient"]), "shininess": m["shininess"]}

    def python_scene(self):
        import celray
        scene = celray.Scene(self.WIDTH, self.HEIGHT)
        scene.background = (0.2, 0.22, 0.25)
        scene.camera = celray.Camera(eye=self.EYE, target=self.TARGET, fovy=self.FOVY)
        scene.light = celray.Light(position=self.LIGHT)
        positions, normals, _, triangles = self.sphere
        scene.add_object(positions, triangles, normals=normals, material=celray.Material(**self.SPHERE_MATERIAL), name="sphere")
        scene.add_object(*self.ground, material=celray.Material(**self.GROUND_MATERIAL), name="ground")
        return scene

    def scene_file(self, name="scene.json", **keys):
        """Writes the scene file with `keys` merged in (image keys into "image"); returns its path."""
        image = {"width": self.WIDTH, "height": self.HEIGHT, "background": [0.2, 0.22, 0.25]}
        image.update(keys.pop("image", {}))
        scene = {"image": image,
                 "camera": {"eye": list(self.EYE), "target": list(self.TARGET), "fovy": self.FOVY},
                 "objects": [{"name": "sphere", "mesh": "sphere.ply", "material": self.material_json(self.SPHERE_MATERIAL)},
                             {"name": "ground", "mesh": "ground.ply", "material": self.material_json(self.GROUND_MATERIAL)}]}
        if "lights" not in keys:
            scene["light"] = {"position": list(self.LIGHT)}
        scene.update(keys)
        with open(self.path(name), "w") as f:
            json.dump(scene, f)
        return self.path(name)

    def file_message(self, **keys):
        """What the scene file's reader says about `keys`, after "<file>: "."""
        import celray
        path = self.scene_file("bad.json", **keys)
        with self.assertRaises(celray.Error) as caught:
            celray.load_scene(path)
        message = str(caught.exception)
        self.assertTrue(message.startswith(path + ": "), message)
        return message[len(path) + 2:]

    def assertSameImage(self, ours, theirs):
        self.assertEqual(ours.shape, theirs.shape)
        self.assertTrue(np.array_equal(ours, theirs), f"{int((ours != theirs).any(axis=-1).sum())} pixels differ")

    def assertSameFile(self, a, b):
        with open(a, "rb") as f1, open(b, "rb") as f2:
            self.assertTrue(f1.read() == f2.read(), f"{a} and {b} differ")
