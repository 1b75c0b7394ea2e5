"""tracer/bench/line_flicker.py, the turntable flicker measurement: its orbit and second difference
on known values, and a short run end to end (every line channel printed, the same ink for any
thread count)."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

SOURCE = os.environ.get("CELRAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE, "tracer", "bench", "line_flicker.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import line_flicker  # noqa: E402


class SecondDifference(unittest.TestCase):
    def test_a_straight_line_has_none(self):
        self.assertEqual(line_flicker.largest_second_difference([10.0, 12.0, 14.0, 16.0]), (0.0, 1))

    def test_a_kink_is_found_at_its_frame(self):
        # ink 100, 100, 110, 100: at frame 2 |100 - 220 + 100| / 110.
        worst, frame = line_flicker.largest_second_difference([100.0, 100.0, 110.0, 100.0])
        self.assertEqual(frame, 2)
        self.assertAlmostEqual(worst, 20.0 / 110.0)

    def test_frames_without_ink_are_passed_over(self):
        self.assertEqual(line_flicker.largest_second_difference([0.0, 0.0, 0.0]), (0.0, None))


class Orbit(unittest.TestCase):
    def test_a_quarter_turn_about_y(self):
        eye = line_flicker.orbit((1.0, 2.0, 0.0), (0.0, 2.0, 0.0), (0.0, 1.0, 0.0), 90.0)
        np.testing.assert_allclose(eye, (0.0, 2.0, -1.0), atol=1e-12)

    def test_the_distance_and_height_stay(self):
        eye, target = (1.45, 1.35, -2.45), (0.0, 0.65, -0.15)
        turned = line_flicker.orbit(eye, target, (0.0, 1.0, 0.0), 7.5)
        self.assertAlmostEqual(np.linalg.norm(np.subtract(turned, target)), np.linalg.norm(np.subtract(eye, target)))
        self.assertAlmostEqual(turned[1], eye[1])


class Run(unittest.TestCase):
    def run_script(self, threads, folder):
        table = os.path.join(folder, f"ink{threads}.csv")
        run = subprocess.run([sys.executable, SCRIPT, "--frames", "3", "--size", "160x90",
                              "--threads", str(threads), "--csv", table], capture_output=True, text=True, timeout=240)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(table) as rows:
            return run.stdout, list(csv.reader(rows))

    def test_every_kind_is_measured_alike_for_any_thread_count(self):
        if not os.path.exists(line_flicker.WUSON):
            self.fail(f"{line_flicker.WUSON}: not found (Debian's assimp-testmodels)")
        with tempfile.TemporaryDirectory() as folder:
            printed, one = self.run_script(1, folder)
            _, two = self.run_script(2, folder)
        self.assertEqual(one, two)
        channels = one[0][2:]
        for kind in line_flicker.known_kinds():
            self.assertIn("line." + kind, channels)
            self.assertIn("line." + kind, printed)
        self.assertIn("line", channels)
        # Three frames, each with ink on its outline.
        outline = channels.index("line.outline") + 2
        self.assertEqual(len(one), 4)
        self.assertTrue(all(float(row[outline]) > 10.0 for row in one[1:]), one)

    def test_a_limit_fails_the_run_and_names_the_channels_over_it(self):
        run = subprocess.run([sys.executable, SCRIPT, "--frames", "3", "--size", "160x90", "--kinds", "outline",
                              "--limit", "0"], capture_output=True, text=True, timeout=240)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertIn("above 0 %: line ", run.stderr)
        self.assertIn("line.outline", run.stderr)

    def test_an_unknown_kind_is_one_line(self):
        run = subprocess.run([sys.executable, SCRIPT, "--kinds", "outline,wiggle", "--frames", "3",
                              "--size", "32x18"], capture_output=True, text=True, timeout=240)
        self.assertEqual(run.returncode, 1)
        self.assertIn("wiggle", run.stderr)
        self.assertEqual(len(run.stderr.strip().splitlines()), 1, run.stderr)


if __name__ == "__main__":
    unittest.main()
