"""A loaded glTF animation from Python: Scene.animation says what it is, Scene.pose_frame(K) poses
frame K as `celray render --frame K` does (time (K - 1) / fps), and a kept TraceScene refits the
posed scene to the bits of a fresh render."""

import base64
import json
import os
import struct
import tempfile
import unittest

import numpy as np

import celray


def write_sliding_triangle(path):
    """A glTF file of one triangle whose node slides from x = 0 to x = 2 over one second (LINEAR),
    with a camera, so the framing does not follow the triangle."""
    positions = struct.pack("<9f", -0.5, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    times = struct.pack("<2f", 0.0, 1.0)
    values = struct.pack("<6f", 0.0, 0.0, 0.0, 2.0, 0.0, 0.0)
    blob = positions + indices + times + values
    views = [(0, 36, 34962), (36, 6, 34963), (44, 8, None), (52, 24, None)]
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0}, {"camera": 0, "translation": [1.0, 0.5, 6.0]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100.0}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [dict({"buffer": 0, "byteOffset": o, "byteLength": n}, **({"target": t} if t else {})) for o, n, t in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-0.5, 0, 0], "max": [0.5, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0.0], "max": [1.0]},
            {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"},
        ],
        "animations": [{"name": "slide", "samplers": [{"input": 2, "output": 3, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}],
    }
    with open(path, "w") as f:
        json.dump(gltf, f)


class Animation(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "slide.gltf")
        write_sliding_triangle(self.path)

    def tearDown(self):
        self.dir.cleanup()

    def test_frames_pose_the_nodes_at_their_times(self):
        scene = celray.load_scene(self.path, 64, 48)
        self.assertEqual(scene.animation, {"name": "slide", "duration": 1.0, "fps": 24.0})
        x = lambda: float(np.asarray(scene.objects[0].matrix)[0, 3])
        self.assertAlmostEqual(x(), 0.0, places=6)  # loaded at frame 1, time 0
        scene.pose_frame(13)  # 0.5 s at 24 fps: half way
        self.assertAlmostEqual(x(), 1.0, places=5)
        scene.pose_frame(3, fps=4)  # 0.5 s again
        self.assertAlmostEqual(x(), 1.0, places=5)
        scene.pose(0.25)
        self.assertAlmostEqual(x(), 0.5, places=5)
        scene.pose(5.0)  # past the end: the last key
        self.assertAlmostEqual(x(), 2.0, places=5)

    def test_a_kept_bvh_refits_the_posed_frames_to_a_fresh_render(self):
        scene = celray.load_scene(self.path, 64, 48)
        traced = celray.TraceScene(scene)
        for frame in (1, 7, 13, 20):
            scene.pose_frame(frame)
            self.assertIn(traced.update(scene), ("refit", "kept"))
            kept = celray.render(scene, traced=traced)
            fresh = celray.render(scene)
            self.assertTrue(np.array_equal(kept, fresh), "frame %d" % frame)
        first, last = celray.load_scene(self.path, 64, 48), celray.load_scene(self.path, 64, 48)
        last.pose_frame(25)
        self.assertFalse(np.array_equal(celray.render(first), celray.render(last)), "the triangle did not move")

    def test_errors(self):
        with self.assertRaisesRegex(celray.Error, 'no animation named "walk"'):
            celray.load_scene(self.path, animation="walk")
        scene = celray.load_scene(self.path, 64, 48)
        with self.assertRaisesRegex(celray.Error, "frames count from 1"):
            scene.pose_frame(0)
        with self.assertRaisesRegex(celray.Error, "finite"):
            scene.pose(float("nan"))
        plain = celray.Scene(32, 32)
        self.assertIsNone(plain.animation)
        with self.assertRaisesRegex(celray.Error, "has no glTF animation"):
            plain.pose(0.0)


if __name__ == "__main__":
    unittest.main()
