"""Rendering releases the GIL; progress and cancel are bridged to the calling thread."""
import os
import signal
import threading
import time
import unittest

import numpy as np

import celray
from celray_test_support import SOURCE_DIR

DEFAULT_SCENE = os.path.join(SOURCE_DIR, "scenes", "default.json")


def big_scene():
    """The default scene at a size and sampling that takes a good fraction of a second to trace."""
    scene = celray.load_scene(DEFAULT_SCENE, width=1920, height=1080)
    scene.samples = 4
    return scene


class Threads(unittest.TestCase):
    def test_cancel_set_by_the_first_progress_call(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=320, height=180)
        event = threading.Event()
        calls = []

        def progress(fraction):
            calls.append(fraction)
            event.set()

        with self.assertRaises(celray.Error) as caught:
            celray.render(scene, progress=progress, cancel=event)
        self.assertEqual(str(caught.exception), DEFAULT_SCENE + ": render cancelled")
        self.assertEqual(calls, [0.0])

    def test_cancel_in_the_middle_of_a_render(self):
        scene = big_scene()
        event = threading.Event()
        seen = []

        def progress(fraction):
            seen.append(fraction)
            if fraction > 0.0:
                event.set()  # some tiles are done: stop the rest

        with self.assertRaises(celray.Error) as caught:
            celray.render(scene, progress=progress, cancel=event)
        self.assertIn("cancelled", str(caught.exception))
        self.assertGreater(max(seen), 0.0)
        self.assertLess(max(seen), 1.0)
        # The scene renders again afterwards.
        scene.samples = 1
        self.assertEqual(celray.render(scene, cancel=threading.Event()).shape, (1080, 1920, 4))

    def test_cancel_from_another_thread_and_a_callable(self):
        scene = big_scene()
        event = threading.Event()
        timer = threading.Timer(0.05, event.set)
        timer.start()
        with self.assertRaises(celray.Error) as caught:
            celray.render(scene, cancel=event)
        timer.join()
        self.assertIn("render cancelled", str(caught.exception))
        with self.assertRaises(celray.Error) as caught:
            celray.render(scene, cancel=lambda: True)
        self.assertIn("render cancelled", str(caught.exception))

    def test_progress_rises_from_0_to_1(self):
        scene = big_scene()
        scene.samples = 2
        seen = []
        image = celray.render(scene, progress=seen.append)
        self.assertEqual(seen[0], 0.0)
        self.assertEqual(seen[-1], 1.0)
        self.assertEqual(seen, sorted(seen))
        self.assertTrue(np.array_equal(image, celray.render(scene)))  # progress changes nothing

    def test_an_exception_in_progress_stops_the_render(self):
        scene = big_scene()

        def progress(fraction):
            if fraction > 0.0:
                raise KeyError("from progress")

        with self.assertRaises(KeyError):
            celray.render(scene, progress=progress)

    def test_the_gil_is_released_while_rendering(self):
        scene = big_scene()
        counter = [0]
        stop = threading.Event()

        def count():
            while not stop.is_set():
                counter[0] += 1

        thread = threading.Thread(target=count)
        thread.start()
        try:
            time.sleep(0.05)
            before = counter[0]
            start = time.perf_counter()
            celray.render(scene)
            seconds = time.perf_counter() - start
            during = counter[0] - before
        finally:
            stop.set()
            thread.join()
        # A thread that held the GIL for the render would leave the counter where it was; this one
        # counted on while the render ran (far more than a handful of switch intervals).
        self.assertGreater(seconds, 0.05)
        self.assertGreater(during, 10000, f"{during} counts in {seconds:.3f} s")

    def test_renders_from_two_threads_at_once(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=640, height=360)
        expected = celray.render(scene, threads=1)
        results = [None, None]

        def work(i):
            results[i] = celray.render(scene, threads=2)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for r in results:
            self.assertTrue(np.array_equal(r, expected))

    def test_ctrl_c_stops_a_render(self):
        scene = big_scene()
        timer = threading.Timer(0.05, os.kill, args=(os.getpid(), signal.SIGINT))
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            celray.render(scene)
        timer.join()

    def test_stats(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=320, height=180)
        scene.samples = 2
        stats = {}
        celray.render(scene, stats=stats)
        self.assertEqual(stats["primary_rays"], 320 * 180 * 4)
        self.assertEqual(stats["triangles"], sum(o.triangle_count for o in scene.objects))
        self.assertGreater(stats["render_seconds"], 0.0)
        with self.assertRaises(TypeError):
            celray.render(scene, stats=[])

    def test_compare_can_be_cancelled(self):
        scene = celray.load_scene(DEFAULT_SCENE, width=320, height=180)
        with self.assertRaises(celray.Error) as caught:
            celray.compare(scene, cancel=lambda: True)
        self.assertIn("compare cancelled", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
