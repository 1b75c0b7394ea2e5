"""The live viewport: a kept scene per viewport, frames rendered progressively off Blender's thread.

view_update (Blender's thread) syncs the KeptScene with the depsgraph: refit when objects moved,
a rebuild only when meshes or materials changed, the settings re-applied for a toon-panel edit.
view_draw asks for the view it shows (size and matrices) and draws the newest finished frame. A
worker thread renders each new request twice: a coarse pass (COARSE_DIVISOR times smaller each
way, drawn scaled up) and then the full one; a newer request (the view moved on) cancels the pass
under way. celray releases the GIL while it renders, so Blender's UI never waits for a frame, and
Python on the worker only touches celray objects, never bpy. The redraw for a finished pass is
tagged from Blender's thread by a timer (bpy is not thread-safe).

Without a display (tests, timings) the same path runs with `render_now`, which renders the passes
of one request on the calling thread and returns them.
"""

import threading
import time

import numpy as np

from . import kept_scene

COARSE_DIVISOR = 4


def coarse_size(width, height):
    return max(1, width // COARSE_DIVISOR), max(1, height // COARSE_DIVISOR)


class Request:
    """One view to show: the full size, the matrices and a serial number (newer is larger)."""
    __slots__ = ("width", "height", "view", "projection", "serial", "settings_serial")

    def __init__(self, width, height, view, projection, serial, settings_serial):
        self.width, self.height, self.view, self.projection = width, height, view, projection
        self.serial, self.settings_serial = serial, settings_serial

    def same_view(self, other):
        return (other is not None and (self.width, self.height, self.settings_serial) ==
                (other.width, other.height, other.settings_serial)
                and np.array_equal(self.view, other.view) and np.array_equal(self.projection, other.projection))


class Frame:
    """A finished pass: the (H, W, 4) float32 image, top-down, and what it shows."""
    __slots__ = ("image", "request", "coarse", "seconds")

    def __init__(self, image, request, coarse, seconds):
        self.image, self.request, self.coarse, self.seconds = image, request, coarse, seconds


class ViewportSession:
    """A KeptScene, the latest request and the newest frame of one viewport."""

    def __init__(self, celray, textures, threads=0):
        self.celray = celray
        self.kept = kept_scene.KeptScene(celray, textures)
        self.threads = threads
        self.lock = threading.Lock()          # the kept scene: syncs and renders take turns
        self._state = threading.Condition()   # request, frame, worker state
        self.request = None
        self.frame = None
        self.settings_serial = 0
        self._serial = 0
        self._worker = None
        self._stopping = False
        self._syncing = False
        self.on_frame = None                  # called (on the worker) when a frame is published
        self.frames_rendered = 0
        self.error = self.failed = None       # the last failed render's message and request

    # -- Blender's thread ------------------------------------------------------------------------
    def sync(self, depsgraph, settings, width, height, view, projection):
        """view_update: the depsgraph into the kept scene (waits for a pass under way to stop)."""
        with self._state:
            self._serial += 1  # cancels the pass under way
            self.settings_serial += 1
            self._syncing = True  # and a BVH build under way: the scene is about to change again
        try:
            with self.lock:
                return self.kept.sync(depsgraph, settings, width, height, view, projection, persistent=True,
                                      defer_bvh=True)
        finally:
            self._syncing = False

    def ask(self, width, height, view, projection):
        """view_draw: the view shown now; starts a render when it differs from the last request."""
        with self._state:
            wanted = Request(width, height, np.array(view, dtype=np.float64),
                             np.array(projection, dtype=np.float64), self._serial + 1, self.settings_serial)
            if wanted.same_view(self.request):
                return
            self._serial += 1
            self.request = wanted
            if self._worker is None or not self._worker.is_alive():
                self._worker = threading.Thread(target=self._work, name="celray viewport", daemon=True)
                self._worker.start()
            self._state.notify_all()

    def busy(self):
        """Whether a pass is under way or waiting (the worker thread is running)."""
        with self._state:
            return self._worker is not None and self._worker.is_alive()

    def newest_frame(self):
        with self._state:
            return self.frame

    def stop(self):
        with self._state:
            self._stopping = True
            self._serial += 1
            self._state.notify_all()
        worker = self._worker
        if worker is not None and worker is not threading.current_thread():
            worker.join(timeout=5.0)

    # -- the passes ------------------------------------------------------------------------------
    def _render_pass(self, request, coarse, cancel=None):
        width, height = coarse_size(request.width, request.height) if coarse else (request.width, request.height)
        started = time.perf_counter()
        with self.lock:
            # The build or refit the last sync left to this thread. A newer view does not cancel it
            # (it needs the BVH too), a sync or stop does.
            self.kept.bring_bvh(lambda: self._syncing or self._stopping)
            self.kept.set_view(width, height, request.view, request.projection)
            image = self.celray.render(self.kept.scene, traced=self.kept.traced, threads=self.threads, cancel=cancel)
        self.frames_rendered += 1
        return Frame(np.asarray(image, dtype=np.float32), request, coarse, time.perf_counter() - started)

    def render_now(self, width, height, view, projection, coarse_pass=True):
        """The passes of one request on this thread (headless use): [coarse frame,] full frame."""
        request = Request(width, height, np.array(view, dtype=np.float64), np.array(projection, dtype=np.float64),
                          0, self.settings_serial)
        frames = [self._render_pass(request, True)] if coarse_pass else []
        frames.append(self._render_pass(request, False))
        with self._state:
            self.request, self.frame = request, frames[-1]
        return frames

    def _work(self):
        while True:
            with self._state:
                # Decided under the state lock, so that an ask() racing with this exit starts a
                # new worker rather than leaving its request unrendered.
                # A request a sync made stale (its serial passed) waits for the next ask, which
                # view_update's redraw brings: rendering it would only be cancelled again.
                if (self._stopping or self.request is None or self._done(self.request)
                        or self.request.serial != self._serial):
                    self._worker = None
                    return
                request = self.request
                shown = self.frame
            # The coarse pass only when this view is not shown at full size already.
            passes = [False] if (shown is not None and not shown.coarse and shown.request.same_view(request)) \
                else [True, False]
            for coarse in passes:
                def cancel(serial=request.serial):
                    return self._serial != serial or self._stopping
                try:
                    frame = self._render_pass(request, coarse, cancel)
                except self.celray.Error as error:
                    if not cancel():
                        self.error, self.failed = str(error), request  # not retried until the view changes
                    break  # cancelled (a newer request): that one renders next
                with self._state:
                    if self._serial != request.serial:
                        break
                    self.frame = frame
                if self.on_frame is not None:
                    self.on_frame()

    def _done(self, request):
        frame = self.frame
        if self.failed is request:
            return True
        return frame is not None and not frame.coarse and frame.request is request
