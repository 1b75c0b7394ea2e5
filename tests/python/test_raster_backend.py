"""backend="raster": the seed's GLSL through OpenGL (headless EGL; llvmpipe without a GPU), the same
image `celray raster` writes, and in agreement with the traced image."""
import os
import unittest

import numpy as np

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, run_celray, within

DEFAULT_SCENE = os.path.join(SOURCE_DIR, "scenes", "default.json")


class RasterBackend(ScratchTestCase):
    def test_raster_equals_the_command_line(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=480, height=270)
        image = celray.render(scene, backend="raster")
        self.assertEqual(image.shape, (270, 480, 4))
        self.assertEqual(image.dtype, np.float32)
        self.assertTrue((image[..., 3] == 1.0).all())  # read back from an RGBA8 target: alpha 1
        celray.write_image(image, self.path("ours.png"))
        cli = run_celray("raster", DEFAULT_SCENE, "--size", "480x270", "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        a, b = celray.read_image(self.path("ours.png")), celray.read_image(self.path("cli.png"))
        self.assertTrue(np.array_equal(a, b), f"{int((a != b).any(axis=-1).sum())} pixels differ")

    def test_raster_agrees_with_trace(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=480, height=270)
        raster = celray.render(scene, backend="raster")
        trace = celray.render(scene, backend="trace")
        to8 = lambda image: np.clip(np.rint(np.clip(image, 0, 1) * 255), 0, 255).astype(np.uint8)
        self.assertGreaterEqual(within(to8(raster), to8(trace), 1), 0.999)
        # Not two copies of one image: the raster's values are 8-bit levels, the tracer's floats.
        self.assertTrue(np.array_equal(raster, np.round(raster * 255) / 255))
        self.assertFalse(np.array_equal(raster, trace))

    def test_raster_with_progress_and_cancel(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=160, height=90)
        seen = []
        celray.render(scene, backend="raster", progress=seen.append, cancel=lambda: False)
        self.assertEqual((seen[0], seen[-1]), (0.0, 1.0))


if __name__ == "__main__":
    unittest.main()
