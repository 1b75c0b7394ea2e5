"""compare(): report.json as a dict, the same keys `celray compare` writes, and the report's files."""
import json
import os
import unittest

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, run_celray

DEFAULT_SCENE = os.path.join(SOURCE_DIR, "scenes", "default.json")


class Compare(ScratchTestCase):
    def test_report_dict_has_the_report_keys(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=320, height=180)
        report = celray.compare(scene)
        self.assertIsInstance(report, dict)
        cli = run_celray("compare", DEFAULT_SCENE, "--size", "320x180", "-o", self.path("cli"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        with open(self.path("cli", "report.json")) as f:
            theirs = json.load(f)
        self.assertEqual(set(report), set(theirs))
        self.assertEqual(set(report["metrics"]), set(theirs["metrics"]))
        self.assertEqual(report["metrics"], theirs["metrics"])  # the same scene compares the same
        self.assertTrue(report["passed"])
        self.assertEqual(report["unexplained"], 0)

    def test_out_dir_writes_the_report_files(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=160, height=90)
        out = self.path("new", "folder")
        report = celray.compare(scene, out_dir=out)
        self.assertEqual(sorted(os.listdir(out)),
                         ["diff.png", "raster.png", "report.html", "report.json", "side_by_side.png", "trace.png"])
        with open(os.path.join(out, "report.json")) as f:
            self.assertEqual(json.load(f), report)
        self.assertEqual(celray.read_image(os.path.join(out, "trace.png")).shape[:2], (90, 160))

    def test_progress_follows_the_trace(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=160, height=90)
        seen = []
        celray.compare(scene, progress=seen.append)
        self.assertEqual((seen[0], seen[-1]), (0.0, 1.0))


if __name__ == "__main__":
    unittest.main()
