"""(a) The factory-startup scene (cube, camera, point light) renders with CELRAY: the image is not
empty, and the cube covers exactly the region where Blender's own camera projects it."""

import itertools
import sys
import os

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_percentage = 25  # 480 x 270: the factory 1920 x 1080 at a quarter
scene.render.film_transparent = True

image = support.render_image(scene)
height, width = image.shape[:2]
support.check((width, height) == (480, 270), f"image is {width}x{height}, not 480x270")
stats = support.engine_stats()
support.check(stats["objects"] == 1 and stats["triangles"] == 12,
              f"exported {stats['objects']} objects, {stats['triangles']} triangles (the cube has 12)")
support.check(not stats["warnings"], f"unexpected warnings {stats['warnings']}")

mask = support.covered(image)
count = int(mask.sum())
support.check(count > 0.02 * width * height, f"only {count} pixels covered")

camera = scene.camera
cube = bpy.data.objects["Cube"]
corners = [cube.matrix_world @ Vector(c) for c in itertools.product((-1.0, 1.0), repeat=3)]
projected = [support.pixel_of(scene, camera, c) for c in corners]
xs = [p[0] for p in projected]
ys = [p[1] for p in projected]
rows, columns = mask.nonzero()
# The covered box equals the projected corners' box to within a pixel (pixel centres sample it).
for name, got, want in (("left", columns.min(), min(xs)), ("right", columns.max() + 1, max(xs)),
                        ("top", rows.min(), min(ys)), ("bottom", rows.max() + 1, max(ys))):
    support.check(abs(got - want) <= 1.0, f"cube's {name} edge at {got}, Blender projects {want:.2f}")

centre_x, centre_y = support.pixel_of(scene, camera, cube.matrix_world.translation)
support.check(mask[int(centre_y), int(centre_x)], "the cube's centre is not covered")
support.check(not mask[2, 2] and not mask[-3, -3], "the corners of the frame are covered")

# The toon look: the three visible faces of the lit cube fall in different bands (distinct colours).
colours = {tuple(round(float(v), 4) for v in image[r, c, :3]) for r, c in zip(rows[::37], columns[::37])}
support.check(len(colours) >= 2, f"the cube shows one colour only: {colours}")
print(f"factory cube: {count} pixels covered, box within 1 px of Blender's projection, "
      f"{len(colours)} colours; {stats}")
