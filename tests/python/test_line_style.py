"""celray.LineStyle is made from the library's field table of the "lines" block: every key of
celray.schema() under "lines." is a keyword and a property with the schema's default, values are
read by the scene file's own reader (its messages, its ranges), and setting one key keeps the rest."""

import math
import unittest

import celray


def snake(key):
    return "".join("_" + c.lower() if c.isupper() else c for c in key)


class LineStyleFromTheSchema(unittest.TestCase):
    def setUp(self):
        self.keys = {e["key"][len("lines."):]: e for e in celray.schema() if e["key"].startswith("lines.")}

    def test_every_schema_key_is_a_keyword_and_a_property_with_its_default(self):
        self.assertIn("inReflections", self.keys)
        style = celray.LineStyle()
        for key, entry in self.keys.items():
            name = snake(key)
            self.assertTrue(hasattr(style, name), name)
            if key == "enabled":
                self.assertTrue(style.enabled)  # a style given draws, as a block given in a file does
            elif key == "kinds":
                self.assertEqual(style.kinds, ["outline", "crease", "depth", "material"])
            elif isinstance(entry["default"], float):
                self.assertTrue(math.isclose(getattr(style, name), entry["default"], rel_tol=1e-6), name)
            elif entry["default"] is not None and entry["type"] != "color":
                self.assertEqual(getattr(style, name), entry["default"], name)
            self.assertIn(name, celray.LineStyle.__doc__)

    def test_a_keyword_sets_its_key_and_the_file_reader_checks_it(self):
        style = celray.LineStyle(width=3.5, min_length=0, in_reflections=False, kinds=["outline", "contour"])
        self.assertEqual((style.width, style.min_length, style.in_reflections), (3.5, 0.0, False))
        self.assertEqual(style.kinds, ["outline", "contour"])
        with self.assertRaises(celray.Error) as caught:
            celray.LineStyle(taper=-1)
        self.assertEqual(str(caught.exception), "LineStyle: lines.taper: must be between 0 and 10000 pixels")
        with self.assertRaises(TypeError):
            celray.LineStyle(thickness=2)

    def test_setting_a_property_checks_it_and_keeps_the_other_keys(self):
        style = celray.LineStyle(enabled=False, width=3.0)
        style.taper = 12
        self.assertEqual((style.taper, style.width, style.enabled), (12.0, 3.0, False))
        with self.assertRaises(celray.Error):
            style.width = 1000
        self.assertEqual(style.width, 3.0)
        style.enabled = True
        self.assertTrue(style.enabled)

    def test_the_first_eight_keys_still_go_by_position(self):
        style = celray.LineStyle(2.5, (1, 0, 0), ["outline"], 40, 0.1, 2, 3, False)
        self.assertEqual((style.width, style.color, style.kinds, style.crease_angle, style.quality, style.priority, style.enabled),
                         (2.5, (1.0, 0.0, 0.0), ["outline"], 40.0, 2, 3, False))


if __name__ == "__main__":
    unittest.main()
