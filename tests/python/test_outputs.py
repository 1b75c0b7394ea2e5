"""Output settings from Python (scene.alpha, color_space, filter, aovs; render(alpha=, filter=);
write_image(alpha=, color_space=)) and the render passes (render_passes, read_passes): each gives
what the same image key gives in a scene file, byte for byte, and a bad value is refused with the
file's own message."""
import unittest

import numpy as np

import celray
from celray_test_support import TwinScenes, run_celray

# One Cryptomatte layer of each type: the scene's pixels see at most two names (a sphere over the
# ground), and only the layers some pixel's ranks fill are written.
ALL_PASSES = ["R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "intensity", "band", "line", "line.outline", "line.crease",
              "line.depth", "line.material", "shadow", "objectId", "materialId"] + [
    f"Crypto{kind}{layer:02d}.{c}" for kind in ("Object", "Material") for layer in range(1) for c in "RGBA"]


class Outputs(TwinScenes):
    def test_alpha_renders_and_writes_as_the_scene_file(self):
        scene = self.python_scene()
        scene.samples = 2
        scene.alpha = True
        ours = celray.render(scene)
        file = self.scene_file(image={"samples": 2, "alpha": True})
        self.assertSameImage(ours, celray.render(celray.load_scene(file)))
        # Coverage alpha: 1 inside, 0 on the (transparent, not composited) background, fractional
        # only at the sphere's edge against the background.
        alpha = ours[..., 3]
        self.assertEqual(float(alpha[2, 2]), 0.0)
        self.assertTrue(np.all(ours[alpha == 0][:, :3] == 0))
        self.assertEqual(float(alpha[self.HEIGHT // 2, self.WIDTH // 2]), 1.0)
        fractional = (alpha > 0) & (alpha < 1)
        self.assertTrue(fractional.any())
        self.assertLess(fractional.mean(), 0.05)
        # render(alpha=True) is the same as the setting.
        plain = self.python_scene()
        plain.samples = 2
        self.assertSameImage(celray.render(plain, alpha=True), ours)
        self.assertFalse(np.array_equal(celray.render(plain), ours))
        # Written with the scene's encoding: the command line's PNG and EXR, byte for byte.
        celray.write_image(ours, self.path("ours.png"), alpha=True)
        cli = run_celray("render", file, "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertSameFile(self.path("ours.png"), self.path("cli.png"))
        self.assertEqual(celray.read_image(self.path("ours.png")).shape, (self.HEIGHT, self.WIDTH, 4))
        celray.write_image(celray.render(scene, clamp_samples=False), self.path("ours.exr"), alpha=True, color_space=scene.color_space)
        cli = run_celray("render", file, "-o", self.path("cli.exr"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertSameFile(self.path("ours.exr"), self.path("cli.exr"))

    def test_the_colour_space_writes_as_the_scene_file(self):
        scene = self.python_scene()
        scene.color_space = "srgb"
        self.assertEqual(scene.color_space, "srgb")
        image = celray.render(scene)
        file = self.scene_file(image={"colorSpace": "srgb"})
        celray.write_image(image, self.path("ours.png"), color_space=scene.color_space)
        cli = run_celray("render", file, "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertSameFile(self.path("ours.png"), self.path("cli.png"))
        celray.write_image(image, self.path("raw.png"))
        raw, srgb = celray.read_image(self.path("raw.png")), celray.read_image(self.path("ours.png"))
        # sRGB-encoding brightens every mid value: the same render, lighter bytes.
        self.assertGreater(srgb[..., :3].mean(), raw[..., :3].mean() + 10)

    def test_filters_render_as_the_scene_file(self):
        scene = self.python_scene()
        scene.samples = 3
        box = celray.render(scene)
        for python_filter, file_filter in ((("gaussian", 2.5), {"type": "gaussian", "width": 2.5}),
                                           ("blackman-harris", {"type": "blackman-harris"}),
                                           ("box:2", {"type": "box", "width": 2})):
            with self.subTest(filter=python_filter):
                scene.filter = python_filter
                ours = celray.render(scene)
                self.assertSameImage(ours, celray.render(celray.load_scene(self.scene_file(image={"samples": 3, "filter": file_filter}))))
                self.assertFalse(np.array_equal(ours, box))
                scene.filter = None
                self.assertSameImage(celray.render(scene, filter=python_filter), ours)
        self.assertEqual(scene.filter, ("box", 1.0))
        scene.filter = "gaussian"
        self.assertEqual(scene.filter, ("gaussian", 3.0))

    def test_passes_are_the_command_lines_aov_file(self):
        scene = self.python_scene()
        scene.samples = 2
        scene.shadows = True
        scene.lines = True
        header = {}
        passes = celray.render_passes(scene, path=self.path("ours.exr"), header=header)
        self.assertEqual(list(passes), ALL_PASSES)
        for name, plane in passes.items():
            self.assertEqual((plane.shape, plane.dtype), ((self.HEIGHT, self.WIDTH), np.float32), name)
        objects = [k[:-len("/name")] for k, v in header.items() if k.endswith("/name") and v == "CryptoObject"]
        self.assertEqual(len(objects), 1, header)
        self.assertIn('"sphere"', header[objects[0] + "/manifest"])  # the objects' Python names
        file = self.scene_file(image={"samples": 2}, shadows=True, lines=True)
        cli = run_celray("render", file, "-o", self.path("cli.png"), "--aov", self.path("cli.exr"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertSameFile(self.path("ours.exr"), self.path("cli.exr"))
        theirs = celray.read_passes(self.path("cli.exr"))
        self.assertEqual(sorted(theirs), sorted(ALL_PASSES))  # an EXR keeps its channels sorted by name
        self.assertTrue(np.array_equal(passes["band"], theirs["band"]))
        # The colour channels are render's image; objectId names the objects in scene order.
        image = celray.render(scene)
        self.assertSameImage(np.dstack([passes[c] for c in "RGBA"]), image)
        ids = passes["objectId"]
        self.assertEqual(set(np.unique(ids).tolist()), {-1.0, 0.0, 1.0})
        self.assertEqual(float(ids[self.HEIGHT // 2, self.WIDTH // 2]), 0.0)
        self.assertTrue(np.all(passes["band"][ids == -1] == 0))
        self.assertTrue(set(np.unique(passes["band"]).tolist()) <= {0.0, 1.0, 2.0})

    def test_the_passes_band_follows_the_toon_model_and_the_scene_picks_the_passes(self):
        scene = self.python_scene()
        scene.toon = celray.Toon(preset="soft")
        scene.aovs = ["band", "objectId"]
        passes = celray.render_passes(scene)
        self.assertEqual(list(passes), ["R", "G", "B", "A", "band", "objectId"])
        theirs = celray.render_passes(celray.load_scene(self.scene_file(toon={"preset": "soft"}, image={"aovs": ["band", "objectId"]})))
        self.assertTrue(np.array_equal(passes["band"], theirs["band"]))
        bands = set(np.unique(passes["band"][passes["objectId"] >= 0]).tolist())
        self.assertTrue(bands <= {0.0, 1.0, 2.0} and len(bands) >= 2, bands)  # soft's bands, not the seed's
        self.assertEqual(list(celray.render_passes(scene, aovs=["Z"])), ["R", "G", "B", "A", "Z"])
        scene.aovs = None
        self.assertEqual(scene.aovs, [])

    def test_bad_output_values_get_the_scene_files_message(self):
        scene = self.python_scene()
        cases = [
            ("filter", ("gaussian", 20), {"filter": {"type": "gaussian", "width": 20}}),
            ("filter", "lanczos", {"filter": {"type": "lanczos"}}),
            ("filter", "gaussian:wide", {"filter": {"type": "gaussian", "width": "wide"}}),
            ("filter", {"type": "box", "size": 2}, {"filter": {"type": "box", "size": 2}}),
            ("color_space", "p3", {"colorSpace": "p3"}),
            ("alpha", "yes", {"alpha": "yes"}),
            ("aovs", ["band", "depth"], {"aovs": ["band", "depth"]}),
            ("aovs", ["band", "band"], {"aovs": ["band", "band"]}),
        ]
        for name, python_value, file_keys in cases:
            with self.subTest(key=name, value=python_value):
                expected = self.file_message(image=file_keys)
                with self.assertRaises(celray.SettingError) as caught:
                    setattr(scene, name, python_value)
                self.assertEqual(str(caught.exception), "scene: " + expected)
        self.assertEqual((scene.filter, scene.color_space, scene.alpha, scene.aovs), (("box", 1.0), "raw", False, []))
        with self.assertRaises(ValueError) as caught:
            celray.render(scene, filter=("box", 0.5))
        self.assertEqual(str(caught.exception), "scene: " + self.file_message(image={"filter": {"type": "box", "width": 0.5}}))
        with self.assertRaises(celray.SettingError):
            celray.render_passes(scene, aovs=["normals"])
        image = celray.render(scene)
        with self.assertRaises(celray.SettingError) as caught:
            celray.write_image(image, self.path("x.png"), color_space="linear")
        self.assertEqual(str(caught.exception), self.path("x.png") + ": " + self.file_message(image={"colorSpace": "linear"}))
        with self.assertRaises(celray.Error):
            celray.write_image((image * 255).astype(np.uint8), self.path("x.png"), alpha=True)


if __name__ == "__main__":
    unittest.main()
