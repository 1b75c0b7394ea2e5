"""A material's own line style and toon model (scenes/README.md, "Styles per object and per
material") from Python: Material(lines=, toon=) renders what the scene file's material blocks
render, on both back ends, and the loaded scene hands the blocks back."""

import json
import os
import unittest

import numpy as np

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase

SPHERE = os.path.join(SOURCE_DIR, "scenes", "meshes", "sphere.ply")


class StyleOverrides(ScratchTestCase):
    def scene_file(self):
        scene = {"image": {"width": 160, "height": 120},
                 "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 40},
                 "toon": {"preset": "cel"}, "lines": {"width": 2, "kinds": ["outline"]},
                 "objects": [{"mesh": SPHERE, "material": {"diffuseColor": [0.2, 0.6, 0.3],
                                                           "lines": {"width": 5, "color": [1, 0, 0]},
                                                           "toon": {"rim": {"enabled": False}}}}]}
        path = self.path("scene.json")
        with open(path, "w") as f:
            json.dump(scene, f)
        return path

    def test_the_loaded_material_hands_its_blocks_back(self):
        material = celray.load_scene(self.scene_file()).objects[0].material
        self.assertEqual(material.lines.width, 5.0)
        self.assertEqual(tuple(material.lines.color), (1.0, 0.0, 0.0))
        self.assertEqual(material.lines.kinds, ["outline"])
        self.assertIsNotNone(material.toon)
        self.assertIsNone(celray.Material().lines)
        self.assertIsNone(celray.Material().toon)

    def test_material_keywords_render_what_the_file_renders(self):
        loaded = celray.load_scene(self.scene_file())
        scene = celray.Scene(width=160, height=120)
        scene.camera = loaded.camera
        scene.toon = celray.Toon("cel")
        scene.lines = celray.LineStyle(width=2, kinds=["outline"])
        toon = celray.Toon("cel")
        toon.rim = None
        material = celray.Material(diffuse=(0.2, 0.6, 0.3), lines=celray.LineStyle(width=5, color=(1, 0, 0), kinds=["outline"]), toon=toon)
        scene.add_mesh(SPHERE, material=material)
        for backend in ("trace", "raster"):
            ours, theirs = celray.render(scene, backend=backend), celray.render(loaded, backend=backend)
            self.assertTrue(np.array_equal(ours, theirs), f"{backend}: {int((ours != theirs).any(axis=-1).sum())} pixels differ")
        # The overrides do change the picture: red lines and no rim, against the plain material.
        plain = celray.Scene(width=160, height=120)
        plain.camera, plain.toon, plain.lines = loaded.camera, celray.Toon("cel"), scene.lines
        plain.add_mesh(SPHERE, material=celray.Material(diffuse=(0.2, 0.6, 0.3)))
        self.assertFalse(np.array_equal(celray.render(plain), celray.render(scene)))

    def test_an_objects_own_toon_is_its_materials_unless_the_material_has_one(self):
        def render(object_toon, material_toon):
            scene = celray.Scene(width=96, height=72)
            scene.camera = celray.Camera(eye=(0, 0, 4), target=(0, 0, 0), fovy=40)
            scene.toon = celray.Toon("cel")
            scene.add_mesh(SPHERE, material=celray.Material(diffuse=(0.2, 0.6, 0.3), toon=material_toon), toon=object_toon)
            return celray.render(scene)
        soft = celray.Toon("soft")
        self.assertTrue(np.array_equal(render(soft, None), render(None, soft)))
        self.assertTrue(np.array_equal(render(soft, celray.Toon("cel")), render(None, None)))
        self.assertFalse(np.array_equal(render(soft, None), render(None, None)))

    def test_bad_values_are_one_error(self):
        with self.assertRaises(celray.Error) as caught:
            celray.Material(toon=celray.Toon("seed"))
        self.assertIn("Material: toon: the celray.Toon has no general toon model", str(caught.exception))
        with self.assertRaises(celray.Error):
            celray.Material(lines="thick")
        scene = celray.Scene(width=32, height=32)  # the seed preset: no model to override
        scene.add_mesh(SPHERE, material=celray.Material(toon=celray.Toon("cel")))
        with self.assertRaises(celray.Error) as caught:
            celray.render(scene)
        self.assertIn("objects[0].material.toon: a toon override needs a preset with the general toon model", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
