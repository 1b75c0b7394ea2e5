"""A new scene's look is celray's `cel` preset (seed stays selectable): the factory cube renders in
flat bands (each face one colour: a handful of distinct colours, no Lambert gradient) with its
feature lines (black outline pixels around it), and the panel's settings come from the schema
(every lines key, the filter), an object's own lines block included."""

import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402
from celray_toon import engine, object_settings, scene_settings  # noqa: E402

celray = engine.import_celray()
scene = bpy.context.scene
settings = scene.celray
support.check(settings.toon_preset == 'cel' and settings.lines, f"a new scene is {settings.toon_preset}, lines {settings.lines}")
items = [i.identifier for i in type(settings).bl_rna.properties["toon_preset"].enum_items]
support.check("seed" in items and "cel" in items, f"presets {items}")
line_keys = {e["key"] for e in celray.schema() if e["key"].startswith("lines.") and e["key"].count(".") == 1}
have = {p.key for p in scene_settings.LINE_PROPERTIES} | {"lines.enabled"}
support.check(have == line_keys, f"lines keys without a property: {line_keys - have}")
support.check(hasattr(settings, "filter_type") and hasattr(settings, "filter_width"), "no filter properties")

scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y = 160, 120
scene.render.resolution_percentage = 100
scene.render.film_transparent = True
image = support.render_image(scene, "cel.exr")
mask = support.covered(image)
# Inside the cube (away from its edges: one pixel in), colours are flat: few distinct values.
inner = mask & np.roll(mask, 2, 0) & np.roll(mask, -2, 0) & np.roll(mask, 2, 1) & np.roll(mask, -2, 1)
colours, counts = np.unique(np.round(image[inner][:, :3], 3), axis=0, return_counts=True)
big = colours[counts > 0.03 * inner.sum()]
support.check(2 <= len(big) <= 4 and counts[counts > 0.03 * inner.sum()].sum() > 0.9 * inner.sum(),
              f"the cel cube is not flat: {len(colours)} colours, the main ones {big}")
# Its lines: near-black pixels along the cube's outline.
dark = mask & (image[..., :3].max(axis=2) < 0.05)
support.check(dark.sum() > 150, f"only {dark.sum()} line pixels")

# Lines off: no black pixels; the object's own lines block (wider) brings more than the scene's.
settings.lines = False
plain = support.render_image(scene, "plain.exr")
support.check((support.covered(plain) & (plain[..., :3].max(axis=2) < 0.05)).sum() < 0.2 * dark.sum(),
              "lines off still draws them")
settings.lines = True
cube = bpy.data.objects["Cube"]
cube.celray.lines_mode = 'OWN'
cube.celray.line_width = 5.0
wide = support.render_image(scene, "wide.exr")
wide_dark = (support.covered(wide) & (wide[..., :3].max(axis=2) < 0.05)).sum()
support.check(wide_dark > 1.5 * dark.sum(), f"the object's own 5 px lines: {wide_dark} dark pixels vs {dark.sum()}")
cube.celray.lines_mode = 'NONE'
none = support.render_image(scene, "none.exr")
support.check((support.covered(none) & (none[..., :3].max(axis=2) < 0.05)).sum() < 0.2 * dark.sum(),
              "an object without lines still draws them")
support.check(object_settings.object_lines(cube) is False, "lines_mode NONE is not False")

# The filter reaches celray.
settings.use_filter, settings.filter_type, settings.samples = True, 'gaussian', 2
built = bpy.context.evaluated_depsgraph_get()
from celray_toon import scene_export  # noqa: E402
description = scene_export.export_scene(built, 32, 24)
celray_scene = scene_export.build_celray_scene(celray, description, settings)
support.check(celray_scene.filter[0] == "gaussian" and celray_scene.samples == 2, f"filter {celray_scene.filter}")
print(f"cel preset: {len(big)} flat colours, {dark.sum()} line pixels, {wide_dark} with 5 px object lines")
