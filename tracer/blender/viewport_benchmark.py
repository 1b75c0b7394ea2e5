"""Times the live viewport's redraws without a display: the viewport session's own code path
(celray_toon/viewport.py, what view_update and view_draw call) on a 1M-triangle sphere while the
view orbits it.

    BLENDER_USER_SCRIPTS=build/tracer/blender/scripts PYTHONPATH=build/python \\
      blender -b --factory-startup --python-use-system-env --addons celray_toon \\
              --python tracer/blender/viewport_benchmark.py -- [--segments 1000] [--redraws 40]

The scene is benchmark.py's sphere with the factory camera and light, the add-on's defaults (`cel`
with its lines, 1 sample). The view is the camera's, turned 1 degree about the sphere's axis per
redraw, at 960x540. Printed: the first frame (the export, the BVH build and both passes); then per
redraw (a new view matrix each time) the full pass as view_draw's worker renders it plus the
copy into the texture's float buffer (display_pixels: what view_draw hands the GPU; the upload and
the draw themselves need a display and are not timed); the coarse pass alone; the worker thread's
path end to end (ask, then wait for the full frame: coarse pass included); and a refit after the
sphere moved (view_update's path). Redraws a second = redraws / their total seconds.
"""

import argparse
import math
import os
import statistics
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import benchmark  # noqa: E402  (the sphere builder)


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="viewport_benchmark.py")
    parser.add_argument("--segments", type=int, default=1000)
    parser.add_argument("--redraws", type=int, default=40)
    parser.add_argument("--width", type=int, default=960)
    parser.add_argument("--height", type=int, default=540)
    return parser.parse_args(argv)


def turned(view, degrees):
    """The view orbiting the world's Z axis (the sphere's) by `degrees`."""
    a = math.radians(degrees)
    rotation = np.eye(4)
    rotation[:2, :2] = [[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]
    return view @ rotation


def rate(seconds, cpu=None):
    line = f"{len(seconds) / sum(seconds):.1f} redraws/s (median {statistics.median(seconds) * 1000:.0f} ms)"
    if cpu:
        # What the process's threads used: on an otherwise idle machine of CORES cores a redraw
        # takes about cpu / CORES of wall time (celray's render is parallel), a figure a
        # saturated machine disturbs less than wall time.
        per = sum(cpu) / len(cpu)
        line += f"; CPU {per * 1000:.0f} ms a redraw, {CORES / per:.1f} redraws/s on {CORES} idle cores"
    return line


CORES = os.cpu_count() or 1


def main():
    options = arguments()
    triangles = benchmark.build_scene(options.segments)
    import celray
    from celray_toon import kept_scene, material_export, viewport, viewport_draw
    scene = bpy.context.scene
    scene.render.engine = 'CELRAY'
    settings = scene.celray
    width, height = options.width, options.height
    print(f"viewport benchmark: {triangles} triangles, {width}x{height}, preset {settings.toon_preset}, "
          f"lines {'on' if settings.lines else 'off'}, samples {settings.samples}, load {os.getloadavg()[0]:.1f}")
    folder = os.path.join(bpy.app.tempdir or "/tmp", "celray-viewport-benchmark")
    os.makedirs(folder, exist_ok=True)
    session = viewport.ViewportSession(celray, material_export.TextureWriter(folder, celray.write_image, False),
                                       threads=settings.threads)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    view, projection = kept_scene.camera_view(depsgraph, width, height)

    started = time.perf_counter()
    session.sync(depsgraph, settings, width, height, view, projection)
    session.render_now(width, height, view, projection)
    first = time.perf_counter() - started
    print(f"first frame {first:.3f} s (sync {session.kept.seconds}, then the coarse and full passes)")

    full, full_cpu, coarse, worker = [], [], [], []
    for i in range(1, options.redraws + 1):
        started, cpu_started = time.perf_counter(), time.process_time()
        (frame,) = session.render_now(width, height, turned(view, i), projection, coarse_pass=False)
        viewport_draw.display_pixels(frame, settings.color_output)
        full.append(time.perf_counter() - started)
        full_cpu.append(time.process_time() - cpu_started)
    for i in range(1, options.redraws + 1):
        request = viewport.Request(width, height, turned(view, -i), projection, 0, session.settings_serial)
        started = time.perf_counter()
        session._render_pass(request, True)
        coarse.append(time.perf_counter() - started)
    for i in range(1, options.redraws + 1):
        started = time.perf_counter()
        session.ask(width, height, turned(view, 0.5 + i), projection)
        while True:
            frame = session.newest_frame()
            if frame is not None and not frame.coarse and frame.request is session.request:
                break
            time.sleep(0.001)
        viewport_draw.display_pixels(frame, settings.color_output)
        worker.append(time.perf_counter() - started)
    session.stop()

    sphere = bpy.data.objects["sphere"]
    sphere.location.x += 0.1
    bpy.context.view_layer.update()
    started = time.perf_counter()
    kind = session.sync(bpy.context.evaluated_depsgraph_get(), settings, width, height, view, projection)
    synced = time.perf_counter() - started
    session.kept.bring_bvh()  # what the worker does before its next pass
    refit = time.perf_counter() - started
    print(f"full pass + texture buffer, a new view each: {rate(full, full_cpu)}")
    print(f"coarse pass ({width // viewport.COARSE_DIVISOR}x{height // viewport.COARSE_DIVISOR}) alone: {rate(coarse)}")
    print(f"worker thread, coarse then full, a new view each: {rate(worker)}")
    print(f"sphere moved: {kind} in {refit:.3f} s, {synced:.3f} s of it on Blender's thread (meshes exported: {session.kept.exported_meshes}; {session.kept.seconds})")
    print(f"load average after: {os.getloadavg()[0]:.1f}")


main()
