"""Times a still of a 1M-triangle Blender scene with CELRAY against Blender's own Cycles (CPU), or
against EEVEE with a Line Art object (--against eevee); --freestyle adds Freestyle's lines to Cycles.

    BLENDER_USER_SCRIPTS=build/tracer/blender/scripts PYTHONPATH=build/python \
      blender -b --factory-startup --python-use-system-env --addons celray_toon \
              --python tracer/blender/benchmark.py -- [--segments 1000] [--repeat 5] [--cycles-samples 16]
              [--against eevee --eevee-samples 1] [--freestyle]

With --against eevee the scene gets a Grease Pencil object with a Line Art modifier over the whole
scene (Blender's own feature lines, computed at each render) and EEVEE renders it with
--eevee-samples anti-aliasing samples (1 by default: EEVEE at its cheapest); CELRAY renders `cel`
with its lines (the add-on's defaults).

The scene is one smooth UV sphere without UVs (segments x segments/2: 998,000 triangles at 1000,
the same count as `celray bench`'s 1m case), the factory camera and light, 1920 x 1080. Each engine renders
through bpy.ops.render.render, so the time is what F12 costs; the median of the repeats is printed,
and for CELRAY the add-on's own split into export, render and the result copy.
"""

import argparse
import statistics
import sys
import time

import bpy
import numpy as np


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="benchmark.py")
    parser.add_argument("--segments", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cycles-samples", type=int, default=16)
    parser.add_argument("--cycles-repeat", type=int, default=None, help="default: --repeat")
    parser.add_argument("--against", choices=("cycles", "eevee"), default="cycles")
    parser.add_argument("--eevee-samples", type=int, default=1)
    parser.add_argument("--freestyle", action="store_true", help="Cycles with Freestyle's lines (issue 25's comparison)")
    return parser.parse_args(argv)


def uv_sphere_mesh(segments, rings, radius=1.5):
    """A smooth UV sphere built with foreach_set (the mesh operator takes minutes at this size)."""
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2.0 * np.pi * np.arange(segments) / segments
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring_points = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    points = (np.concatenate([[[0.0, 0.0, 1.0]], ring_points, [[0.0, 0.0, -1.0]]]) * radius).astype(np.float32)
    s = np.arange(segments)
    n = (s + 1) % segments
    first = lambda ring: 1 + (ring - 1) * segments  # noqa: E731
    tops = np.stack([np.zeros(segments, np.int64), first(1) + s, first(1) + n], 1)
    bottoms = np.stack([first(rings - 1) + s, np.full(segments, len(points) - 1), first(rings - 1) + n], 1)
    r = np.arange(1, rings - 1)[:, None]
    quads = np.stack([first(r) + s, first(r + 1) + s, first(r + 1) + n, first(r) + n], -1).reshape(-1, 4)
    loops = np.concatenate([tops.ravel(), quads.ravel(), bottoms.ravel()]).astype(np.int32)
    sizes = np.concatenate([np.full(segments, 3), np.full(len(quads), 4), np.full(segments, 3)]).astype(np.int32)
    mesh = bpy.data.meshes.new("sphere")
    mesh.vertices.add(len(points))
    mesh.vertices.foreach_set("co", points.ravel())
    mesh.loops.add(len(loops))
    mesh.loops.foreach_set("vertex_index", loops)
    mesh.polygons.add(len(sizes))
    mesh.polygons.foreach_set("loop_start", (np.cumsum(sizes) - sizes).astype(np.int32))
    mesh.polygons.foreach_set("loop_total", sizes)
    mesh.polygons.foreach_set("use_smooth", np.ones(len(sizes), dtype=bool))
    mesh.update()
    return mesh


def build_scene(segments):
    bpy.data.objects.remove(bpy.data.objects["Cube"])
    mesh = uv_sphere_mesh(segments, segments // 2)
    mesh.materials.append(bpy.data.materials["Material"])
    sphere = bpy.data.objects.new("sphere", mesh)
    bpy.context.scene.collection.objects.link(sphere)
    mesh.calc_loop_triangles()
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 1920, 1080, 100
    return len(mesh.loop_triangles)


cpu_times = {}


def time_renders(scene, repeat):
    """Wall-clock seconds per render; the process's CPU seconds (all threads) go to cpu_times, a
    figure that a busy machine disturbs less."""
    times = []
    for _ in range(repeat):
        started, cpu_started = time.perf_counter(), time.process_time()
        bpy.ops.render.render()
        times.append(time.perf_counter() - started)
        cpu_times.setdefault(scene.render.engine, []).append(time.process_time() - cpu_started)
    return times


def main():
    options = arguments()
    triangles = build_scene(options.segments)
    scene = bpy.context.scene
    print(f"benchmark: {triangles} triangles, 1920x1080, Blender {bpy.app.version_string}")

    scene.render.engine = 'CELRAY'
    from celray_toon import engine
    splits, export_cpu = [], []
    celray_times = []
    for _ in range(options.repeat):
        celray_times += time_renders(scene, 1)
        stats = engine.last_render_stats
        if not stats:
            raise SystemExit("benchmark: the CELRAY render failed")
        sync = stats["sync_seconds"]
        export_cpu.append(sync["export_cpu"])
        splits.append((sync["export"], sync["scene"] + sync["bvh"] + stats["render_seconds"], stats["result_seconds"]))
    export, render, result = (statistics.median(s[i] for s in splits) for i in range(3))

    print(f"CELRAY  F12 median {statistics.median(celray_times):.3f} s over {len(celray_times)} "
          f"(Blender export {export:.3f} s, CPU {statistics.median(export_cpu):.3f} s, celray scene + BVH + render {render:.3f} s, result {result:.3f} s); all: "
          + ", ".join(f"{t:.3f}" for t in celray_times), flush=True)
    if options.against == 'eevee':
        add_line_art(scene)
        scene.render.engine = 'BLENDER_EEVEE'
        scene.eevee.taa_render_samples = options.eevee_samples
        other = 'BLENDER_EEVEE'
        # Blender's GPU module cannot be asked in background mode (it crashes): the GL here is
        # whatever EGL gives, Mesa's llvmpipe on the project's machine.
        described = f"EEVEE + Line Art ({options.eevee_samples} samples)"
    else:
        scene.render.engine = 'CYCLES'
        scene.cycles.device = 'CPU'
        scene.cycles.samples = options.cycles_samples
        scene.cycles.use_denoising = False
        scene.cycles.use_adaptive_sampling = False
        other = 'CYCLES'
        described = f"Cycles (CPU, {options.cycles_samples} samples, no denoising, no adaptive sampling)"
        if options.freestyle:
            # Freestyle's default line set (visible silhouette, border and crease edges), as a
            # Blender user turns it on: the lines celray draws, at Blender's cost for them.
            scene.render.use_freestyle = True
            scene.render.line_thickness_mode = 'ABSOLUTE'
            scene.render.line_thickness = 1.5
            described = described[:-1] + ", Freestyle's default line set)"
    other_times = time_renders(scene, options.cycles_repeat or options.repeat)

    cpu = {engine_name: statistics.median(values) for engine_name, values in cpu_times.items()}
    print(f"CPU seconds per render, median: CELRAY {cpu['CELRAY']:.3f}, {other} {cpu[other]:.3f}")
    print(f"{described} F12 median {statistics.median(other_times):.3f} s over {len(other_times)}; all: "
          + ", ".join(f"{t:.3f}" for t in other_times))
    print(f"ratio {other} / CELRAY: {statistics.median(other_times) / statistics.median(celray_times):.2f}")


def add_line_art(scene):
    """A Grease Pencil object whose Line Art modifier draws the whole scene's feature lines (what
    Blender's "Scene Line Art" menu entry makes), with a black stroke material."""
    data = bpy.data.grease_pencils.new("Line Art")
    layer = data.layers.new("Lines")
    layer.frames.new(scene.frame_current)
    material = bpy.data.materials.new("Line Art")
    bpy.data.materials.create_gpencil_data(material)
    material.grease_pencil.color = (0.0, 0.0, 0.0, 1.0)
    data.materials.append(material)
    holder = bpy.data.objects.new("Line Art", data)
    scene.collection.objects.link(holder)
    modifier = holder.grease_pencil_modifiers.new("Line Art", 'GP_LINEART')
    modifier.source_type = 'SCENE'
    modifier.target_layer = layer.info
    modifier.target_material = material
    return holder


if __name__ == "__main__":
    main()
