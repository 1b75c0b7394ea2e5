"""Times a still of a 1M-triangle Blender scene with CELRAY against Blender's own Cycles (CPU).

    BLENDER_USER_SCRIPTS=build/tracer/blender/scripts PYTHONPATH=build/python \
      blender -b --factory-startup --python-use-system-env --addons celray_toon \
              --python tracer/blender/benchmark.py -- [--segments 1000] [--repeat 5] [--cycles-samples 16]

The scene is one smooth UV sphere (segments x segments/2: 998,000 triangles at 1000, the same count
as `celray bench`'s 1m case), the factory camera and light, 1920 x 1080. Each engine renders
through bpy.ops.render.render, so the time is what F12 costs; the median of the repeats is printed,
and for CELRAY the add-on's own split into export, render and the result copy.
"""

import argparse
import statistics
import sys
import time

import bpy


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="benchmark.py")
    parser.add_argument("--segments", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cycles-samples", type=int, default=16)
    parser.add_argument("--cycles-repeat", type=int, default=None, help="default: --repeat")
    return parser.parse_args(argv)


def build_scene(segments):
    bpy.data.objects.remove(bpy.data.objects["Cube"])
    bpy.ops.mesh.primitive_uv_sphere_add(segments=segments, ring_count=segments // 2, radius=1.5)
    bpy.ops.object.shade_smooth()
    sphere = bpy.context.active_object
    sphere.data.materials.append(bpy.data.materials["Material"])
    sphere.data.calc_loop_triangles()
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 1920, 1080, 100
    return len(sphere.data.loop_triangles)


def time_renders(scene, repeat):
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        bpy.ops.render.render()
        times.append(time.perf_counter() - started)
    return times


def main():
    options = arguments()
    triangles = build_scene(options.segments)
    scene = bpy.context.scene
    print(f"benchmark: {triangles} triangles, 1920x1080, Blender {bpy.app.version_string}")

    scene.render.engine = 'CELRAY'
    from celray_toon import engine
    splits = []
    celray_times = []
    for _ in range(options.repeat):
        celray_times += time_renders(scene, 1)
        stats = engine.last_render_stats
        if not stats:
            raise SystemExit("benchmark: the CELRAY render failed")
        splits.append((stats["export_seconds"], stats["render_seconds"], stats["result_seconds"]))
    export, render, result = (statistics.median(s[i] for s in splits) for i in range(3))

    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = options.cycles_samples
    scene.cycles.use_denoising = False
    scene.cycles.use_adaptive_sampling = False
    cycles_times = time_renders(scene, options.cycles_repeat or options.repeat)

    print(f"CELRAY  F12 median {statistics.median(celray_times):.3f} s over {len(celray_times)} "
          f"(export {export:.3f} s, celray render {render:.3f} s, result {result:.3f} s); all: "
          + ", ".join(f"{t:.3f}" for t in celray_times))
    print(f"Cycles  F12 median {statistics.median(cycles_times):.3f} s over {len(cycles_times)} "
          f"(CPU, {options.cycles_samples} samples, no denoising, no adaptive sampling); all: "
          + ", ".join(f"{t:.3f}" for t in cycles_times))


main()
