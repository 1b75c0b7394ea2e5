"""render_svg: the visible lines as vector strokes, the very file `celray render --svg` writes, the
same for any thread count, and refused with one line for a file it cannot write."""
import json
import os
import re
import unittest

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, run_celray


class Svg(ScratchTestCase):
    def scene_file(self):
        path = self.path("cube.json")
        with open(path, "w") as f:
            json.dump({"image": {"width": 320, "height": 240}, "camera": {"eye": [3, 2.5, 4], "target": [0, 0, 0], "fovy": 40},
                       "lines": {"width": 2.5, "color": [0.2, 0.1, 0.0]},
                       "objects": [{"mesh": os.path.join(SOURCE_DIR, "scenes", "meshes", "cube.ply")}]}, f)
        return path

    def test_render_svg_writes_what_the_command_line_writes(self):
        scene_path = self.scene_file()
        stats = {}
        text = celray.render_svg(celray.load_scene(scene_path), path=self.path("py.svg"), threads=1, stats=stats)
        with open(self.path("py.svg")) as f:
            self.assertEqual(f.read(), text)
        done = run_celray("render", scene_path, "-o", self.path("cube.png"), "--svg", self.path("cli.svg"))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(self.path("cli.svg")) as f:
            self.assertEqual(f.read(), text)
        self.assertIn('viewBox="0 0 320 240"', text)
        # A flat-shaded cube seen from a corner: six contour edges and three creases, in the style's colour and width.
        self.assertEqual(stats["strokes"], text.count("<path "))
        self.assertIn('stroke="#331a00" stroke-width="2.5"', text)
        for kind in ("contour", "crease", "border", "material"):
            self.assertIn(f'<g id="{kind}"', text)
        crease = text[text.index('<g id="crease"'):text.index('<g id="border"')]
        self.assertEqual(len(re.findall(r" L", crease)), 3)

    def test_the_document_is_the_same_for_any_thread_count(self):
        scene = celray.load_scene(self.scene_file())
        one = celray.render_svg(scene, threads=1)
        for threads in (2, 5):
            self.assertEqual(celray.render_svg(scene, threads=threads), one)

    def test_a_file_it_cannot_write_is_one_error(self):
        scene = celray.load_scene(self.scene_file())
        target = self.path("missing", "folder", "out.svg")
        with self.assertRaises(celray.Error) as raised:
            celray.render_svg(scene, path=target)
        self.assertIn(target, str(raised.exception))
        self.assertNotIn("\n", str(raised.exception))
        self.assertFalse(os.path.exists(target))


if __name__ == "__main__":
    unittest.main()
