"""Sequences from Python: Camera.turntable(frame, frames) is the command line's --turntable camera,
so a frame rendered from Python and written is byte for byte the CLI's frame."""
import os
import unittest

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, run_celray

SCENE = os.path.join(SOURCE_DIR, "scenes", "sphere_point.json")


class Frames(ScratchTestCase):
    def test_frame_one_is_the_camera_and_a_quarter_turn_turns(self):
        camera = celray.Camera(eye=(0, 1, 4))
        self.assertEqual(camera.turntable(1, 8).eye, camera.eye)
        self.assertEqual(camera.turntable(9, 8).eye, camera.eye)
        eye = camera.turntable(3, 8).eye
        for got, want in zip(eye, (4.0, 1.0, 0.0)):
            self.assertAlmostEqual(got, want, places=5)
        with self.assertRaises(celray.Error):
            camera.turntable(1, 0)

    def test_a_frame_from_python_is_the_cli_frame(self):
        scene = celray.load_scene(SCENE, width=64, height=48)
        scene.camera = scene.camera.turntable(3, 8)
        celray.write_image(celray.render(scene), self.path("python.png"))
        cli = run_celray("render", SCENE, "--size", "64x48", "--turntable", "8", "--frame", "3", "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        with open(self.path("python.png"), "rb") as a, open(self.path("cli.png"), "rb") as b:
            self.assertTrue(a.read() == b.read())


if __name__ == "__main__":
    unittest.main()
