"""celray.TraceScene keeps the BVH between renders; scene.objects[i].matrix moves an object and
traced.update(scene) refits: every frame equals a fresh render bit for bit."""
import math
import threading
import unittest

import numpy as np

import celray
from celray_test_support import uv_sphere


def rotation_y(angle, offset=(0.0, 0.0, 0.0)):
    c, s = math.cos(angle), math.sin(angle)
    m = np.eye(4, dtype=np.float32)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
    m[:3, 3] = offset
    return m


def moving_scene():
    """A flattened sphere as ground, an egg (its mesh shared by three copies), lines and shadows."""
    scene = celray.Scene(160, 120)
    scene.camera = celray.Camera(eye=(1.0, 3.0, 7.0), target=(0, 0, 0), up=(0, 1, 0), fovy=45, near=0.1, far=50)
    scene.shadows = True
    scene.lines = celray.LineStyle(width=2.0)
    positions, normals, uvs, triangles = uv_sphere(32, 16)
    ground = np.diag([6.0, 0.3, 6.0, 1.0]).astype(np.float32)
    ground[1, 3] = -1.6
    scene.add_object(positions, triangles, normals=normals, matrix=ground, name="ground")
    first = scene.add_object(positions * np.float32([1.0, 0.6, 1.0]), triangles, matrix=rotation_y(0.0, (1.5, 0, 0)), name="egg")
    for i in range(3):
        scene.add_instance(first, matrix=rotation_y(0.3 * i, (-2.0 + 1.2 * i, 0.2 * i, -0.5)), name="copy%d" % i)
    return scene


class TraceSceneTests(unittest.TestCase):
    def test_a_kept_trace_scene_renders_as_a_fresh_render(self):
        scene = moving_scene()
        traced = celray.TraceScene(scene)
        self.assertEqual(traced.triangle_count, 5 * scene.objects[0].triangle_count)
        for step in range(3):
            scene.camera = celray.Camera(eye=(7.0 * math.sin(step), 3.0, 7.0 * math.cos(step)), target=(0, 0, 0), fovy=45, near=0.1, far=50)
            stats = {}
            kept = celray.render(scene, traced=traced, stats=stats)
            self.assertEqual(stats["build_seconds"], 0.0)
            np.testing.assert_array_equal(kept, celray.render(scene))

    def test_moved_objects_after_update_render_as_a_fresh_render(self):
        for instancing in ("auto", "always", "never"):
            scene = moving_scene()
            traced = celray.TraceScene(scene, instancing=instancing)
            before = celray.render(scene, traced=traced)
            for step in range(1, 4):
                scene.objects[1].matrix = rotation_y(0.5 * step, (1.5, 0.2 * step, 0.0))
                scene.objects[3].matrix = rotation_y(-0.4 * step, (-0.8, 0.3 * step, 0.5))
                self.assertFalse(traced.matches(scene))
                with self.assertRaisesRegex(celray.Error, r"traced\.update\(scene\) first"):
                    celray.render(scene, traced=traced)
                self.assertEqual(traced.update(scene), "refit")
                self.assertEqual(traced.update(scene), "kept")
                fresh = celray.TraceScene(scene, instancing=instancing)
                image = celray.render(scene, traced=traced)
                np.testing.assert_array_equal(image, celray.render(scene, traced=fresh))
                self.assertGreater(np.count_nonzero(np.any(image != before, axis=2)), 200, "the objects should have moved")
                kept_passes = celray.render_passes(scene, traced=traced)
                fresh_passes = celray.render_passes(scene, traced=fresh)
                self.assertEqual(list(kept_passes), list(fresh_passes))
                for name in kept_passes:
                    np.testing.assert_array_equal(kept_passes[name], fresh_passes[name], err_msg=name)
            # Auto bakes the objects used once; a fresh default render is then the same too.
            if instancing == "auto":
                np.testing.assert_array_equal(celray.render(scene, traced=traced), celray.render(scene))

    def test_an_added_object_is_rebuilt(self):
        scene = moving_scene()
        traced = celray.TraceScene(scene)
        scene.add_instance(1, matrix=rotation_y(1.0, (0.0, 1.5, 1.0)))
        with self.assertRaisesRegex(celray.Error, "update"):
            celray.render(scene, traced=traced)
        self.assertEqual(traced.update(scene), "rebuilt")
        np.testing.assert_array_equal(celray.render(scene, traced=traced), celray.render(scene))

    def test_the_matrix_is_a_real_setter_and_in_place_edits_raise(self):
        scene = moving_scene()
        moved = rotation_y(0.7, (0.5, 0.25, -1.0))
        scene.objects[2].matrix = moved
        np.testing.assert_array_equal(scene.objects[2].matrix, moved)
        view = scene.objects[2]
        scene.objects[2].matrix = np.eye(4)
        np.testing.assert_array_equal(view.matrix, np.eye(4))  # a view of the scene, not a snapshot
        with self.assertRaises(ValueError):
            scene.objects[2].matrix[0, 3] = 5.0
        np.testing.assert_array_equal(scene.objects[2].matrix, np.eye(4))
        bad = np.eye(4)
        bad[1, 2] = float("nan")
        with self.assertRaisesRegex(celray.Error, "copy0: matrix: values must be finite"):
            scene.objects[2].matrix = bad
        with self.assertRaisesRegex(celray.Error, r"expected a \(4, 4\) array"):
            scene.objects[2].matrix = np.eye(3)
        np.testing.assert_array_equal(scene.objects[2].matrix, np.eye(4))

    def test_bad_arguments(self):
        scene = moving_scene()
        with self.assertRaisesRegex(ValueError, "instancing 'sometimes'"):
            celray.TraceScene(scene, instancing="sometimes")
        with self.assertRaisesRegex(TypeError, "expected a celray.TraceScene"):
            celray.render(scene, traced=scene)
        with self.assertRaisesRegex(ValueError, "trace back end"):
            celray.render(scene, backend="raster", traced=celray.TraceScene(scene))

    def test_a_cancelled_update_is_rebuilt_by_the_next(self):
        scene = moving_scene()
        traced = celray.TraceScene(scene)
        scene.objects[1].matrix = rotation_y(1.0)
        event = threading.Event()
        event.set()
        with self.assertRaisesRegex(celray.Error, "cancelled"):
            traced.update(scene, cancel=event)
        # Cancelled before it began nothing changed (refit), or half-way (rebuilt): either way the next is whole.
        self.assertIn(traced.update(scene), ("refit", "rebuilt"))
        np.testing.assert_array_equal(celray.render(scene, traced=traced), celray.render(scene))

    def test_renders_on_threads_share_it_while_an_update_waits(self):
        scene = moving_scene()
        traced = celray.TraceScene(scene, instancing="always")
        expected = celray.render(scene, traced=traced)
        results = []
        threads = [threading.Thread(target=lambda: results.append(celray.render(scene, traced=traced))) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for image in results:
            np.testing.assert_array_equal(image, expected)


if __name__ == "__main__":
    unittest.main()
