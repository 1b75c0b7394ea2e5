"""The general toon model from Python (celray.Toon with celray.Band, Highlight, Rim, a ramp): a
scene built in Python renders byte-identical to the same toon block in a scene file, each key
changes the picture, and a bad value is refused with the scene file's own message."""
import os
import unittest

import numpy as np

import celray
from celray_test_support import TwinScenes, run_celray

TOON_BLOCK = {
    "lighting": "point",
    "silhouetteLine": False,
    "bands": [{"above": 0, "color": [0.12, 0.1, 0.2]}, {"above": 0.3, "level": 0.8}, {"above": 0.7, "level": 1.05}],
    "softness": 0.04,
    "shadowTint": [0.5, 0.45, 0.7],
    "highlight": {"threshold": 0.93, "softness": 0.02, "color": [1, 1, 0.92]},
    "rim": {"threshold": 0.35, "width": 0.05, "color": [0.95, 0.9, 0.75], "litSideOnly": True},
}
LIGHT_COLOR = (1.0, 0.93, 0.85)


def python_toon():
    return celray.Toon(lighting="point", silhouette_line=False,
                       bands=[celray.Band(0, color=(0.12, 0.1, 0.2)), celray.Band(0.3, level=0.8), celray.Band(above=0.7, level=1.05)],
                       softness=0.04, shadow_tint=(0.5, 0.45, 0.7),
                       highlight=celray.Highlight(threshold=0.93, softness=0.02, color=(1, 1, 0.92)),
                       rim=celray.Rim(threshold=0.35, width=0.05, color=(0.95, 0.9, 0.75), lit_side_only=True))


class ToonModel(TwinScenes):
    def model_scene(self, toon=None):
        scene = self.python_scene()
        light = scene.light
        light.color = LIGHT_COLOR
        scene.light = light
        scene.toon = python_toon() if toon is None else toon
        return scene

    def model_file(self, toon=TOON_BLOCK):
        return self.scene_file(light={"position": list(self.LIGHT), "color": list(LIGHT_COLOR)}, toon=toon)

    def test_bands_rim_and_highlight_render_as_the_scene_file(self):
        ours = celray.render(self.model_scene())
        self.assertSameImage(ours, celray.render(celray.load_scene(self.model_file())))
        celray.write_image(ours, self.path("ours.png"))
        cli = run_celray("render", self.model_file(), "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertSameFile(self.path("ours.png"), self.path("cli.png"))
        # Not the seed's look: the general model shades.
        self.assertFalse(np.array_equal(ours, celray.render(self.python_scene())))

    def test_each_key_changes_the_image_as_in_the_file(self):
        full = celray.render(self.model_scene())
        changes = {
            "rim": (None, {"enabled": False}),
            "highlight": (None, {"enabled": False}),
            "softness": (0.0, 0.0),
            "shadow_tint": ((0.2, 0.2, 0.9), [0.2, 0.2, 0.9]),
            "bands": ([celray.Band(0, level=0.3), celray.Band(0.5, level=1.0)], [{"above": 0, "level": 0.3}, {"above": 0.5, "level": 1.0}]),
        }
        file_keys = {"rim": "rim", "highlight": "highlight", "softness": "softness", "shadow_tint": "shadowTint", "bands": "bands"}
        for name, (python_value, file_value) in changes.items():
            with self.subTest(key=name):
                toon = python_toon()
                setattr(toon, name, python_value)
                changed = celray.render(self.model_scene(toon))
                self.assertFalse(np.array_equal(changed, full), f"{name} changed nothing")
                block = dict(TOON_BLOCK, **{file_keys[name]: file_value})
                self.assertSameImage(changed, celray.render(celray.load_scene(self.model_file(block))))

    def test_the_light_colour_tints_the_lit_bands(self):
        white = self.model_scene()
        light = white.light
        light.color = (1.0, 1.0, 1.0)
        white.light = light
        tinted = celray.render(self.model_scene())
        plain = celray.render(white)
        lit = (plain[..., 3] == 1) & (plain[..., 2] > 0.3)
        self.assertTrue(lit.any())
        # LIGHT_COLOR's blue is 0.85: the lit pixels' blue drops, their red stays.
        self.assertLess(tinted[..., 2][lit].mean(), plain[..., 2][lit].mean() * 0.95)
        self.assertAlmostEqual(float(tinted[..., 0][lit].mean()), float(plain[..., 0][lit].mean()), delta=0.01)

    def test_a_ramp_that_is_a_fifo_or_a_device_is_refused_at_once(self):
        # Opening a FIFO with no writer blocks (and would ignore Ctrl-C, Esc in Blender), /dev/zero
        # never ends: both are refused before anything opens them, as textures are. A ramp is
        # loaded data: read when the Toon is made, not at each render.
        os.mkfifo(self.path("fifo.png"))
        os.symlink("/dev/zero", self.path("zero.png"))
        for name in ("fifo.png", "zero.png"):
            with self.assertRaises(celray.Error) as caught:
                celray.Toon(lighting="point", ramp=self.path(name))
            self.assertTrue(str(caught.exception).startswith(self.path(name) + ": is not a regular file"), str(caught.exception))

    def test_a_preset_with_overrides_and_a_ramp_as_in_the_file(self):
        scene = self.model_scene(celray.Toon(preset="cel", rim=celray.Rim(threshold=0.45), highlight={"multiplier": 1.3}))
        scene.lines = True  # a file's cel preset turns the lines on; a Python scene says so itself
        self.assertTrue(scene.toon.feature_lines)
        file = self.model_file({"preset": "cel", "rim": {"threshold": 0.45}, "highlight": {"multiplier": 1.3}})
        self.assertSameImage(celray.render(scene), celray.render(celray.load_scene(file)))
        toon = scene.toon
        self.assertAlmostEqual(toon.rim.threshold, 0.45, places=6)
        self.assertAlmostEqual(toon.rim.width, 0.04, places=6)  # cel's, kept
        self.assertAlmostEqual(toon.highlight.multiplier, 1.3, places=6)
        self.assertIsNone(toon.highlight.color)

        ramp = np.array([[[30, 20, 60], [120, 90, 140], [220, 200, 180], [255, 250, 235]]], dtype=np.uint8)
        celray.write_image(ramp, self.path("ramp.png"))
        ramped = self.model_scene(celray.Toon(lighting="point", ramp=self.path("ramp.png"), shadow_color=(0.05, 0.05, 0.1)))
        self.assertEqual(ramped.toon.ramp, self.path("ramp.png"))
        self.assertIsNone(ramped.toon.bands)
        file = self.model_file({"lighting": "point", "ramp": "ramp.png", "shadowColor": [0.05, 0.05, 0.1]})
        self.assertSameImage(celray.render(ramped), celray.render(celray.load_scene(file)))

    def test_the_model_reads_back_as_set(self):
        toon = python_toon()
        self.assertTrue(toon.general_model)
        self.assertEqual([b.level is None for b in toon.bands], [True, False, False])
        self.assertEqual(toon.bands[0].scene_keys(), {"above": 0.0, "color": toon.bands[0].color})
        np.testing.assert_allclose(toon.bands[0].color, (0.12, 0.1, 0.2), rtol=1e-6)
        self.assertAlmostEqual(toon.bands[2].level, 1.05, places=6)
        np.testing.assert_allclose(toon.shadow_tint, (0.5, 0.45, 0.7), rtol=1e-6)
        self.assertIsNone(toon.shadow_color)
        self.assertTrue(toon.rim.lit_side_only)
        toon.shadow_tint = None
        self.assertIsNone(toon.shadow_tint)
        self.assertFalse(celray.Toon().general_model)
        self.assertIsNone(celray.Toon().bands)
        self.assertIsNone(celray.Toon().highlight)
        # What a Toon gives back is what it takes: the same toon again.
        again = celray.Toon(lighting="point", silhouette_line=False, bands=toon.bands, softness=toon.softness,
                            highlight=toon.highlight, rim=toon.rim)
        self.assertSameImage(celray.render(self.model_scene(again)), celray.render(self.model_scene(toon)))


class ToonModelErrors(TwinScenes):
    """Each bad value raises celray.SettingError (a ValueError) with the scene file's message: the
    same words after "Toon: " as after "<file>: toon." for the same block."""

    CASES = [
        (dict(bands=[celray.Band(0, level=1), celray.Band(0, level=0.5)]), {"bands": [{"above": 0, "level": 1}, {"above": 0, "level": 0.5}]}),
        (dict(bands=[celray.Band(0.1, level=1)]), {"bands": [{"above": 0.1, "level": 1}]}),
        (dict(bands=[celray.Band(0)]), {"bands": [{"above": 0}]}),
        (dict(bands=[celray.Band(0, color=(1, 0, 0), level=1)]), {"bands": [{"above": 0, "color": [1, 0, 0], "level": 1}]}),
        (dict(bands=[celray.Band(0, level=1), celray.Band(0.3, level=1), celray.Band(0.4, level=1)], softness=0.2),
         {"bands": [{"above": 0, "level": 1}, {"above": 0.3, "level": 1}, {"above": 0.4, "level": 1}], "softness": 0.2}),
        (dict(softness=0.1), {"softness": 0.1}),
        (dict(preset="cel", softness=1.5), {"preset": "cel", "softness": 1.5}),
        (dict(preset="cel", shadow_color=(-1, 0, 0)), {"preset": "cel", "shadowColor": [-1, 0, 0]}),
        (dict(preset="cel", shadow_color=(1, 0, 0), shadow_tint=(1, 1, 1)), {"preset": "cel", "shadowColor": [1, 0, 0], "shadowTint": [1, 1, 1]}),
        (dict(preset="cel", highlight=celray.Highlight(color=(1, 1, 1), multiplier=2)), {"preset": "cel", "highlight": {"color": [1, 1, 1], "multiplier": 2}}),
        (dict(preset="cel", highlight=celray.Highlight(threshold=-0.5)), {"preset": "cel", "highlight": {"threshold": -0.5}}),
        (dict(preset="cel", rim=celray.Rim(threshold=1.5)), {"preset": "cel", "rim": {"threshold": 1.5}}),
        (dict(preset="cel", rim={"threshold": 0.2, "glow": 1}), {"preset": "cel", "rim": {"threshold": 0.2, "glow": 1}}),
        (dict(preset="cel", rim=celray.Rim(lit_side_only="yes")), {"preset": "cel", "rim": {"litSideOnly": "yes"}}),
        (dict(preset="cel", ramp=""), {"preset": "cel", "ramp": ""}),
        (dict(preset="noir"), {"preset": "noir"}),
        (dict(lighting="sun"), {"lighting": "sun"}),
        (dict(preset="cel", softness=1e39), {"preset": "cel", "softness": 1e39}),
    ]

    def test_bad_values_get_the_scene_files_message(self):
        for python_keys, file_block in self.CASES:
            with self.subTest(block=file_block):
                expected = self.file_message(toon=file_block)
                self.assertTrue(expected.startswith("toon."), expected)
                with self.assertRaises(celray.SettingError) as caught:
                    celray.Toon(**python_keys)
                self.assertEqual(str(caught.exception), "Toon: " + expected[len("toon."):])

    def test_setting_errors_are_value_errors_and_change_nothing(self):
        self.assertTrue(issubclass(celray.SettingError, ValueError))
        self.assertTrue(issubclass(celray.SettingError, celray.Error))
        toon = celray.Toon(preset="cel")
        with self.assertRaises(ValueError) as caught:
            toon.softness = float("nan")
        self.assertEqual(str(caught.exception), "Toon: softness: must be finite and within float range")
        with self.assertRaises(ValueError):
            toon.rim = celray.Rim(width=2)
        self.assertAlmostEqual(toon.softness, 0.02, places=6)
        self.assertAlmostEqual(toon.rim.width, 0.04, places=6)
        with self.assertRaises(TypeError):
            celray.Band(0, hue=3)
        with self.assertRaises(TypeError):
            celray.Toon(preset="cel", rim=celray.Material())


class RimPower(unittest.TestCase):
    """The rim's power, declared once in the library, is a keyword, a property and a schema entry."""

    def test_power_is_a_rim_keyword_read_back_and_checked(self):
        toon = celray.Toon(preset="cel", rim=celray.Rim(power=2))
        self.assertEqual(toon.rim.power, 2.0)
        self.assertEqual(celray.Toon(preset="cel").rim.power, 1.0)
        toon.rim = {"power": 0.5}
        self.assertEqual(toon.rim.power, 0.5)
        with self.assertRaises(celray.SettingError) as caught:
            celray.Toon(preset="cel", rim=celray.Rim(power=0))
        self.assertEqual(str(caught.exception), "Toon: rim.power: must be in (0, 16]")
        with self.assertRaises(TypeError):
            celray.Rim(powr=2)

    def test_schema_lists_every_key_with_its_default_and_range(self):
        schema = {entry["key"]: entry for entry in celray.schema()}
        power = schema["toon.rim.power"]
        self.assertEqual(power["type"], "float")
        self.assertEqual(power["default"], 1.0)
        self.assertEqual((power["min"], power["max"], power["min_open"], power["max_open"]), (0.0, 16.0, True, False))
        self.assertEqual(power["uniform"], "model.rim.power")
        self.assertEqual(schema["toon.preset"]["choices"], celray.presets())
        self.assertEqual(schema["toon.lighting"]["choices"], ["seed", "point"])
        self.assertEqual(schema["lines.width"]["default"], 2.0)
        self.assertEqual(schema["image.samples"]["default"], 1)
        # Every key of the rim and the highlight is a keyword of its class (snake_case).
        for block, cls in (("toon.rim.", celray.Rim), ("toon.highlight.", celray.Highlight)):
            for key in schema:
                if key.startswith(block):
                    name = "".join("_" + c.lower() if c.isupper() else c for c in key[len(block):])
                    self.assertTrue(hasattr(cls, name), f"{cls.__name__}.{name}")


if __name__ == "__main__":
    unittest.main()
