"""Several lights from Python (scene.lights, celray.Light with a type): a scene built in Python
renders byte-identical to the same "lights" list in a scene file, the key light is chosen as the
file chooses it, and a bad light is refused with the file's own message."""
import unittest

import numpy as np

import celray
from celray_test_support import TwinScenes, run_celray

LIGHTS = [
    {"type": "point", "position": [2.5, 4.0, 5.0]},
    {"type": "directional", "direction": [1.0, -0.2, 0.0], "color": [0.2, 0.3, 0.9], "intensity": 0.8, "shadows": False},
    {"type": "spot", "position": [-1.5, 3.0, 1.5], "direction": [0.4, -1.0, -0.3], "innerAngle": 10, "outerAngle": 28,
     "color": [1.0, 0.7, 0.4]},
]


def python_lights():
    return [celray.Light(type="point", position=(2.5, 4.0, 5.0)),
            celray.Light(type="directional", direction=(1.0, -0.2, 0.0), color=(0.2, 0.3, 0.9), intensity=0.8, shadows=False),
            celray.Light(type="spot", position=(-1.5, 3.0, 1.5), direction=(0.4, -1.0, -0.3), inner_angle=10, outer_angle=28,
                         color=(1.0, 0.7, 0.4))]


class Lights(TwinScenes):
    def lit_scene(self, lights, shadows=True):
        scene = self.python_scene()
        scene.shadows = shadows
        scene.lights = lights
        return scene

    def test_several_lights_render_as_the_scene_file(self):
        for count in (2, 3):
            with self.subTest(lights=count):
                ours = celray.render(self.lit_scene(python_lights()[:count]))
                file = self.scene_file(lights=LIGHTS[:count], shadows=True)
                self.assertSameImage(ours, celray.render(celray.load_scene(file)))
                celray.write_image(ours, self.path("ours.png"))
                cli = run_celray("render", file, "-o", self.path("cli.png"))
                self.assertEqual(cli.returncode, 0, cli.stderr)
                self.assertSameFile(self.path("ours.png"), self.path("cli.png"))
                # The fill lights add to the key light's picture.
                alone = celray.render(self.lit_scene(None))
                self.assertFalse(np.array_equal(ours, alone))
                self.assertGreater(float(ours[..., :3].sum()), float(alone[..., :3].sum()))

    def test_the_key_light_is_chosen_as_in_the_file(self):
        # The directional light as the key, its intensity left at 1.
        lights = python_lights()
        lights[1].intensity = None
        unkeyed = celray.render(self.lit_scene(lights))
        lights[1].key = True
        keyed = celray.render(self.lit_scene(lights))
        entries = [dict(e) for e in LIGHTS]
        del entries[1]["intensity"]
        entries[1]["key"] = True
        self.assertSameImage(keyed, celray.render(celray.load_scene(self.scene_file(lights=entries, shadows=True))))
        self.assertFalse(np.array_equal(keyed, unkeyed))
        scene = self.lit_scene(lights)
        self.assertTrue(scene.light.directional)
        self.assertEqual([light.type for light in scene.lights], ["directional", "point", "spot"])

    def test_a_spot_key_light_of_any_intensity_renders_as_the_scene_file(self):
        # The key light's intensity and cone scale the band intensity (scenes/README.md, lights).
        key = {"type": "spot", "position": [0.5, 4.0, 2.0], "direction": [-0.1, -1.0, -0.4], "innerAngle": 15, "outerAngle": 30,
               "intensity": 1.4}
        python_key = celray.Light(type="spot", position=(0.5, 4.0, 2.0), direction=(-0.1, -1.0, -0.4), inner_angle=15,
                                  outer_angle=30, intensity=1.4)
        ours = celray.render(self.lit_scene([python_key] + python_lights()[1:2]))
        file = self.scene_file(lights=[key] + LIGHTS[1:2], shadows=True)
        self.assertSameImage(ours, celray.render(celray.load_scene(file)))
        plain = celray.render(self.lit_scene([celray.Light(type="point", position=(0.5, 4.0, 2.0))] + python_lights()[1:2]))
        self.assertFalse(np.array_equal(ours, plain))
        scene = self.lit_scene([python_key])
        self.assertEqual(scene.lights[0].type, "spot")
        self.assertAlmostEqual(scene.lights[0].intensity, 1.4, places=6)

    def test_the_lights_read_back_and_render_the_same_again(self):
        scene = self.lit_scene(python_lights())
        first = celray.render(scene)
        lights = scene.lights
        self.assertEqual([light.type for light in lights], ["point", "directional", "spot"])
        self.assertAlmostEqual(lights[1].intensity, 0.8, places=6)
        self.assertFalse(lights[1].shadows)
        self.assertIsNone(lights[2].shadows)
        self.assertAlmostEqual(lights[2].outer_angle, 28.0, places=6)
        self.assertIsNone(lights[0].direction)
        scene.lights = lights
        self.assertSameImage(celray.render(scene), first)
        # Dicts of the file's keys are entries too.
        scene.lights = LIGHTS
        self.assertSameImage(celray.render(scene), first)
        # A list entry as scene.light is the key of a one-light list; the fill lights stay.
        scene.light = celray.Light(type="point", position=(2.5, 4.0, 5.0), color=(1, 1, 1))
        self.assertEqual(len(scene.lights), 3)
        self.assertSameImage(celray.render(scene), first)

    def test_a_one_light_list_is_the_seed_light(self):
        seed = celray.render(self.python_scene())
        self.assertSameImage(celray.render(self.lit_scene([celray.Light(type="point", position=self.LIGHT)], shadows=False)), seed)

    def test_bad_lights_get_the_scene_files_message(self):
        point = {"type": "point", "position": [1, 2, 3]}
        entry_cases = [
            (dict(type="spot", position=(0, 3, 0), direction=(0, -1, 0), inner_angle=40, outer_angle=30),
             {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "innerAngle": 40, "outerAngle": 30}),
            (dict(type="directional", position=(0, 3, 0)), {"type": "directional", "position": [0, 3, 0]}),
            (dict(type="spot", position=(0, 3, 0)), {"type": "spot", "position": [0, 3, 0]}),
            (dict(type="point", position=(0, 3, 0), outer_angle=20), {"type": "point", "position": [0, 3, 0], "outerAngle": 20}),
            (dict(type="point", position=(0, 3, 0), intensity=-1), {"type": "point", "position": [0, 3, 0], "intensity": -1}),
            (dict(type="point", position=(0, 3, 0), color=(1, -1, 0)), {"type": "point", "position": [0, 3, 0], "color": [1, -1, 0]}),
            (dict(type="laser"), {"type": "laser"}),
            (dict(type="directional", direction=(0, 0, 0)), {"type": "directional", "direction": [0, 0, 0]}),
        ]
        for python_keys, file_entry in entry_cases:
            with self.subTest(entry=file_entry):
                expected = self.file_message(lights=[point, file_entry])
                self.assertTrue(expected.startswith("lights[1]."), expected)
                with self.assertRaises(celray.SettingError) as caught:
                    celray.Light(**python_keys)
                self.assertEqual(str(caught.exception), "Light: " + expected[len("lights[1]."):])

        scene = self.python_scene()
        list_cases = [
            ([celray.Light(type="point", position=(1, 2, 3), key=True), celray.Light(type="point", position=(3, 2, 1), key=True)],
             [dict(point, key=True), {"type": "point", "position": [3, 2, 1], "key": True}]),
            ([celray.Light(type="point", position=(1, 2, 3), key=False)], [dict(point, key=False)]),
            ([celray.Light(type="point", position=(1, 2, 3)), celray.Light(type="point", position=(1, 2, 3), ambient_strength=0.3)],
             [point, dict(point, ambientStrength=0.3)]),
            ([], []),
            ([celray.Light(type="point", position=(1, 2, k)) for k in range(9)], [dict(point, position=[1, 2, k]) for k in range(9)]),
        ]
        key_before = scene.light.position
        for python_list, file_list in list_cases:
            with self.subTest(lights=file_list):
                expected = self.file_message(lights=file_list)
                with self.assertRaises(ValueError) as caught:
                    scene.lights = python_list
                self.assertEqual(str(caught.exception), "scene: " + expected)
        self.assertEqual(scene.light.position, key_before)  # nothing changed
        self.assertEqual(len(scene.lights), 1)
        # NaN and inf, which JSON cannot hold, get the file's words for a number past float range.
        expected = self.file_message(lights=[point, {"type": "point", "position": [1, 2, 1e39]}])
        with self.assertRaises(celray.SettingError) as caught:
            scene.lights = [celray.Light(type="point", position=(1, 2, float("inf")))]
        self.assertEqual(str(caught.exception), "Light: " + expected[len("lights[1]."):])
        with self.assertRaises(celray.SettingError):
            celray.Light(position=(1, 2, 3), intensity=2)  # the seed's light has no intensity
        with self.assertRaises(TypeError):
            scene.lights = [celray.Material()]


if __name__ == "__main__":
    unittest.main()
