"""Blender's materials and lights reach celray (each checked by the render's pixels):
a red Principled BSDF cube renders red; a checker Image Texture (made here, in memory only) shows
its two colours on a plane through a UV Map node; two coloured lights both count (each one's hue
shows where it shines, and turning one off changes the picture); a node setup celray cannot map
gets one warning naming the material and the viewport colour."""

import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y = 160, 120
scene.render.resolution_percentage = 100
scene.render.film_transparent = True
scene.celray.lines = False
scene.celray.toon_preset = 'cel'  # a new scene's default; 'seed' lights as the seed's shader does
cube = bpy.data.objects["Cube"]


def principled(name, colour):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    material.diffuse_color = (0.1, 0.9, 0.1, 1.0)  # a viewport colour that must not be used
    material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = colour
    return material


def mean_colour(image):
    mask = support.covered(image)
    support.check(mask.sum() > 500, f"only {mask.sum()} pixels covered")
    return image[mask][:, :3].mean(axis=0)


# 1. A red Principled cube renders red (not the viewport's green, not grey).
red = principled("Red", (0.8, 0.02, 0.02, 1.0))
cube.data.materials.clear()
cube.data.materials.append(red)
image = support.render_image(scene, "red.exr")
r, g, b = mean_colour(image)
support.check(r > 4 * g and r > 4 * b and r > 0.15, f"the red Principled cube renders {r:.3f} {g:.3f} {b:.3f}")
support.check(not support.engine_stats()["warnings"], f"warnings {support.engine_stats()['warnings']}")

# 2. A node setup celray cannot map: one warning naming the material, the viewport colour.
noise = red.node_tree.nodes.new("ShaderNodeTexNoise")
red.node_tree.links.new(noise.outputs["Color"], red.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
image = support.render_image(scene, "noise.exr")
warnings = support.engine_stats()["warnings"]
named = [w for w in warnings if "'Red'" in w]
support.check(len(named) == 1 and "viewport colour" in named[0], f"warnings {warnings}")
r, g, b = mean_colour(image)
support.check(g > 4 * r and g > 4 * b, f"the fallback is not the viewport green: {r:.3f} {g:.3f} {b:.3f}")

# 3. A checker image texture shows: a plane facing the camera, a 2x2 checker of red and blue made
# here (a generated image: no file on disk), read through a UV Map node, extension EXTEND.
for obj in list(bpy.data.objects):
    if obj.type == 'MESH':
        bpy.data.objects.remove(obj)
bpy.ops.mesh.primitive_plane_add(size=2.0, location=(0.0, 0.0, 0.0))
plane = bpy.context.active_object
plane.data.uv_layers[0].name = "checker uv"
plane.data.uv_layers.new(name="other")            # the active one: the texture must not read it
plane.data.uv_layers.active_index = 1
camera = scene.camera
camera.location = (0.0, 0.0, 3.0)
camera.rotation_euler = (0.0, 0.0, 0.0)
checker = bpy.data.images.new("checker", 8, 8, alpha=True)
texels = np.zeros((8, 8, 4), np.float32)
texels[..., 3] = 1.0
cells = (np.add.outer(np.arange(8) // 4, np.arange(8) // 4) % 2).astype(bool)
texels[cells] = (1.0, 0.0, 0.0, 1.0)
texels[~cells] = (0.0, 0.0, 1.0, 1.0)
checker.pixels.foreach_set(texels.ravel())
textured = bpy.data.materials.new("Checker")
textured.use_nodes = True
nodes, links = textured.node_tree.nodes, textured.node_tree.links
texture_node = nodes.new("ShaderNodeTexImage")
texture_node.image = checker
texture_node.interpolation = 'Closest'
texture_node.extension = 'EXTEND'
uv_node = nodes.new("ShaderNodeUVMap")
uv_node.uv_map = "checker uv"
links.new(uv_node.outputs["UV"], texture_node.inputs["Vector"])
links.new(texture_node.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
plane.data.materials.append(textured)
for light in [o for o in bpy.data.objects if o.type == 'LIGHT']:
    light.location = (0.0, -5.0, 5.0)  # N.L about 0.7: the mid band, below the highlight
image = support.render_image(scene, "checker.exr")
support.check(not support.engine_stats()["warnings"], f"warnings {support.engine_stats()['warnings']}")
mask = support.covered(image)
rows, columns = mask.nonzero()
top, bottom, left, right = rows.min(), rows.max(), columns.min(), columns.max()
quarter = lambda fy, fx: image[int(top + fy * (bottom - top)), int(left + fx * (right - left)), :3]  # noqa: E731
# The image's bottom-left texel (Blender's rows are bottom-up) is cell (0, 0): blue, at uv (0, 0),
# the plane's bottom-left corner as the camera sees it.
samples = {"bottom-left": quarter(0.75, 0.25), "bottom-right": quarter(0.75, 0.75),
           "top-left": quarter(0.25, 0.25), "top-right": quarter(0.25, 0.75)}
blue = lambda c: c[2] > 3 * c[0] and c[2] > 0.05  # noqa: E731
redish = lambda c: c[0] > 3 * c[2] and c[0] > 0.05  # noqa: E731
support.check(blue(samples["bottom-left"]) and blue(samples["top-right"]) and redish(samples["bottom-right"])
              and redish(samples["top-left"]), f"the checker does not show: {samples}")

# Without the UV Map node the texture reads the map active for render (as Blender's renders do),
# not the one active for editing: here "other", all zeros, so one texel (blue) covers the plane.
links.remove(uv_node.outputs["UV"].links[0])
plane.data.uv_layers["checker uv"].active_render = False
plane.data.uv_layers["other"].active_render = True
for loop_uv in plane.data.uv_layers["other"].data:
    loop_uv.uv = (0.0, 0.0)
single = support.render_image(scene, "render_uv.exr")
support.check(all(blue(single[int(top + fy * (bottom - top)), int(left + fx * (right - left)), :3])
                  for fy in (0.25, 0.75) for fx in (0.25, 0.75)), "the texture did not read the render UV map")
# The texture's alpha feeding the BSDF's Alpha: one warning (celray's textures are opaque).
links.new(texture_node.outputs["Alpha"], nodes["Principled BSDF"].inputs["Alpha"])
support.render_image(scene, "alpha.exr")
warnings = support.engine_stats()["warnings"]
support.check(len(warnings) == 1 and "'Checker'" in warnings[0] and "alpha" in warnings[0], f"warnings {warnings}")
links.remove(nodes["Principled BSDF"].inputs["Alpha"].links[0])

# Emission (times its strength) and Alpha reach celray's material uniforms.
from celray_toon import engine, scene_export  # noqa: E402
celray = engine.import_celray()
bsdf = red.node_tree.nodes["Principled BSDF"]
red.node_tree.links.remove(bsdf.inputs["Base Color"].links[0])
bsdf.inputs["Emission"].default_value = (0.2, 0.4, 0.6, 1.0)
bsdf.inputs["Emission Strength"].default_value = 2.0
bsdf.inputs["Alpha"].default_value = 0.5
holder = bpy.data.objects.new("holder", bpy.data.meshes["Cube"] if "Cube" in bpy.data.meshes else plane.data.copy())
scene.collection.objects.link(holder)
holder.data = holder.data.copy()
holder.data.materials.clear()
holder.data.materials.append(red)
bpy.context.view_layer.update()
from celray_toon import material_export  # noqa: E402
writer = material_export.TextureWriter(support.temporary_path(""), celray.write_image, True)
description = scene_export.export_scene(bpy.context.evaluated_depsgraph_get(), 32, 24, writer)
built = scene_export.build_celray_scene(celray, description, scene.celray)
held = next(o for o in built.objects if o.name == "holder").material
support.check(np.allclose(held.emission, (0.4, 0.8, 1.2)) and abs(held.opacity - 0.5) < 1e-6
              and np.allclose(held.diffuse, (0.8, 0.02, 0.02)), f"uniforms {held.emission} {held.opacity} {held.diffuse}")
support.check(held.lines is None and held.toon is None, f"styles nobody set: {held.lines} {held.toon}")
# The material's own line and toon rows (materials[].lines.*, materials[].toon.* of the schema)
# reach celray.Material's lines= and toon=, over the scene's style and preset.
red.celray.use_lines_width, red.celray.lines_width = True, 4.0
red.celray.use_lines_color, red.celray.lines_color = True, (1.0, 0.0, 0.0)
red.celray.use_toon_rim_enabled, red.celray.toon_rim_enabled = True, False
description = scene_export.export_scene(bpy.context.evaluated_depsgraph_get(), 32, 24, writer)
built = scene_export.build_celray_scene(celray, description, scene.celray)
held = next(o for o in built.objects if o.name == "holder").material
support.check(held.lines is not None and held.lines.width == 4.0 and tuple(held.lines.color) == (1.0, 0.0, 0.0),
              f"the material's lines {held.lines}")
support.check(held.toon is not None and held.toon.rim is None, f"the material's toon {held.toon}")
support.check(not [w for w in description.warnings if "per-material" in w], f"warnings {description.warnings}")
red.celray.use_lines_width = red.celray.use_lines_color = red.celray.use_toon_rim_enabled = False
bpy.data.objects.remove(holder)

# 4. Two coloured lights both count: a red point light on the left, a blue one on the right, a
# white plane between: its left half reddish, its right half bluish; without the blue light the
# right half loses its blue.
textured.node_tree.links.remove(texture_node.outputs["Color"].links[0])
nodes["Principled BSDF"].inputs["Base Color"].default_value = (1.0, 1.0, 1.0, 1.0)
for light in [o for o in bpy.data.objects if o.type == 'LIGHT']:
    bpy.data.objects.remove(light)
scene.celray.toon_preset = 'cel'
for name, colour, x in (("Red light", (1.0, 0.1, 0.1), -1.2), ("Blue light", (0.1, 0.2, 1.0), 1.2)):
    data = bpy.data.lights.new(name, 'SPOT')
    data.color, data.energy = colour, 60.0  # celray intensity about 0.8 at the plane
    data.spot_size, data.spot_blend = np.radians(50.0), 0.1
    light = bpy.data.objects.new(name, data)
    scene.collection.objects.link(light)
    light.location = (x, 0.0, 1.5)
image = support.render_image(scene, "two_lights.exr")
stats = support.engine_stats()
support.check(len(stats["lights"]) == 2, f"exported lights {stats['lights']}")
middle = image.shape[0] // 2
left_colour = image[middle, left + (right - left) // 5, :3]
right_colour = image[middle, right - (right - left) // 5, :3]
support.check(left_colour[0] > 1.5 * left_colour[2], f"the red light does not show on the left: {left_colour}")
support.check(right_colour[2] > 1.5 * right_colour[0], f"the blue light does not show on the right: {right_colour}")
bpy.data.objects.remove(bpy.data.objects["Blue light"])
alone = support.render_image(scene, "one_light.exr")
right_alone = alone[middle, right - (right - left) // 5, :3]
support.check(right_alone[2] < right_colour[2] - 0.05, f"the blue light made no difference: {right_alone} vs {right_colour}")
print(f"materials and lights: red {r:.3f}, checker {samples}, two lights {left_colour} {right_colour}")
