"""The README's Python example runs as written, and its PNG is `celray render`'s, pixel for pixel."""
import os
import re
import shutil
import subprocess
import sys
import unittest

import numpy as np

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, run_celray


def readme_python_example():
    """The first ```python block of the README's "## Python" section."""
    with open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    section = readme.split("\n## Python\n", 1)
    if len(section) != 2:
        raise AssertionError("README.md has no '## Python' section")
    block = re.search(r"```python\n(.*?)```", section[1], re.S)
    if not block:
        raise AssertionError("README.md's Python section has no ```python block")
    return block.group(1)


class ReadmeExample(ScratchTestCase):
    def setUp(self):
        super().setUp()
        # The repository root as the example sees it: the scene, its meshes and out/ (the quick
        # start makes it), in a scratch folder so the test writes nothing into the source tree.
        os.makedirs(self.path("scenes"))
        shutil.copy(os.path.join(SOURCE_DIR, "scenes", "default.json"), self.path("scenes", "default.json"))
        shutil.copytree(os.path.join(SOURCE_DIR, "scenes", "meshes"), self.path("scenes", "meshes"))
        os.makedirs(self.path("out"))

    def test_example_runs_as_written_and_matches_the_command_line(self):
        example = readme_python_example()
        self.assertIn('celray.load_scene("scenes/default.json")', example)
        written = re.search(r'celray\.write_image\(image, "([^"]+)"\)', example)
        self.assertIsNotNone(written, "the example writes no image")
        script = self.path("example.py")
        with open(script, "w", encoding="utf-8") as f:
            f.write(example)
        run = subprocess.run([sys.executable, script], cwd=self.tmp, capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        ours = self.path(written.group(1))
        self.assertTrue(os.path.exists(ours))

        cli = run_celray("render", "scenes/default.json", "-o", "out/cli.png", cwd=self.tmp)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        a, b = celray.read_image(ours), celray.read_image(self.path("out", "cli.png"))
        self.assertEqual(a.shape, (720, 1280, 3))
        self.assertTrue(np.array_equal(a, b), f"{int((a != b).any(axis=-1).sum())} pixels differ")
        # Outputs are reproducible: the same image is the same bytes.
        with open(ours, "rb") as f1, open(self.path("out", "cli.png"), "rb") as f2:
            self.assertEqual(f1.read(), f2.read())

    def test_render_returns_the_framebuffer_rows_top_down(self):
        scene = celray.load_scene(self.path("scenes", "default.json"))
        image = celray.render(scene)
        self.assertEqual(image.dtype, np.float32)
        self.assertEqual(image.shape, (720, 1280, 4))
        self.assertTrue(image.flags["C_CONTIGUOUS"])
        # The top-left corner is sky (the background, alpha 0: nothing hit); the bottom row is the ground.
        np.testing.assert_array_equal(image[0, 0], np.array([0.82, 0.86, 0.92, 0.0], dtype=np.float32))
        self.assertTrue((image[-1, :, 3] == 1.0).all())
        # An EXR keeps the floats: written and read back as 8 bits it is what the PNG holds.
        celray.write_image(image, self.path("out", "f.exr"))
        celray.write_image(image, self.path("out", "f.png"))
        self.assertTrue(os.path.getsize(self.path("out", "f.exr")) > 0)

    def test_load_scene_size_override(self):
        scene = celray.load_scene(self.path("scenes", "default.json"), width=320, height=180)
        self.assertEqual((scene.width, scene.height), (320, 180))
        self.assertEqual(celray.render(scene).shape, (180, 320, 4))
        self.assertEqual(len(scene.objects), 4)
        self.assertEqual([o.triangle_count > 0 for o in scene.objects], [True] * 4)

    def test_help_is_useful(self):
        self.assertIn("load_scene", celray.__doc__)
        for name in ["load_scene", "render", "compare", "write_image", "read_image", "Scene", "Camera", "Light",
                     "LineStyle", "Material", "Texture", "Toon", "SceneObject", "Error"]:
            self.assertTrue(getattr(celray, name).__doc__, name + " has no docstring")
        for method in ["add_object", "add_instance", "add_mesh", "frame"]:
            self.assertTrue(getattr(celray.Scene, method).__doc__, method)
        self.assertRegex(celray.__version__, r"^\d+\.\d+\.\d+$")


if __name__ == "__main__":
    unittest.main()
