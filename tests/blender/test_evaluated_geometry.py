"""(c) What CELRAY renders is the evaluated geometry: a cube with a subdivision modifier (render
level 2, viewport level 1, so the render's own depsgraph must be the one exported), two linked
duplicates of it (Alt+D: one mesh, each object its own modifier) and an empty instancing their
collection. The exported triangle count is the evaluated loop triangles times the instances, and
the image shows rounded cubes: where the unsubdivided cube's outermost corner would be, there is
background, and there is cube again once the modifier is off for rendering."""

import itertools
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_percentage = 25    # 480 x 270
scene.render.film_transparent = True

cube = bpy.data.objects["Cube"]
subdivision = cube.modifiers.new("subdivision", 'SUBSURF')
subdivision.levels, subdivision.render_levels = 1, 2
group = bpy.data.collections.new("cubes")
scene.collection.children.link(group)
for collection in list(cube.users_collection):
    collection.objects.unlink(cube)
group.objects.link(cube)
cube.location = (0.0, -2.5, 0.0)
for offset in (2.5, 5.0):
    # What Alt+D makes: a new object (its own modifiers and matrix) sharing the mesh data.
    duplicate = cube.copy()
    group.objects.link(duplicate)
    duplicate.location = (0.0, -2.5 + offset, 0.0)
duplicates = [o for o in group.objects]
support.check(len(duplicates) == 3 and len({o.data.name for o in duplicates}) == 1,
              "three linked duplicates sharing one mesh")
support.check(all(len(o.modifiers) == 1 for o in duplicates), "each duplicate keeps the modifier")

instancer = bpy.data.objects.new("instancer", None)
instancer.instance_type = 'COLLECTION'
instancer.instance_collection = group
instancer.location = (-4.0, 0.0, 2.5)
scene.collection.objects.link(instancer)
scene.camera.location = (18.0, -3.0, 9.0)
scene.camera.rotation_euler = (0.0, 0.0, 0.0)
scene.camera.rotation_mode = 'QUATERNION'
scene.camera.rotation_quaternion = (Vector((-2.0, 0.0, 1.2)) - scene.camera.location).to_track_quat('-Z', 'Y')

bpy.context.view_layer.update()   # the matrices of the moved objects and the camera
instances = 6
# Catmull-Clark level 2 of a cube: 6 x 4^2 quads, two triangles each.
per_cube = 6 * 4 ** 2 * 2
image = support.render_image(scene, "subdivided.exr")
stats = support.engine_stats()
print(f"subdivided: {stats}")
support.check(stats["objects"] == instances, f"exported {stats['objects']} objects, not {instances}")
support.check(stats["triangles"] == per_cube * instances,
              f"exported {stats['triangles']} triangles, evaluated: {per_cube} x {instances}")
support.check(stats["celray_triangles"] == per_cube * instances,
              f"celray holds {stats['celray_triangles']} triangles, not {per_cube * instances}")

# The render depsgraph's evaluated mesh agrees with the formula (Blender's own count).
depsgraph = bpy.context.evaluated_depsgraph_get()
subdivision.levels = 2
depsgraph.update()
evaluated = cube.evaluated_get(depsgraph).to_mesh()
evaluated.calc_loop_triangles()
support.check(len(evaluated.loop_triangles) == per_cube, f"Blender evaluates {len(evaluated.loop_triangles)}")
cube.evaluated_get(depsgraph).to_mesh_clear()
subdivision.levels = 1


def outer_corner_pixels(obj, matrix):
    """For an instance of the unit cube, the pixel just inside its outermost projected corner."""
    centre = support.pixel_of(scene, scene.camera, matrix @ Vector((0, 0, 0)))
    corners = [support.pixel_of(scene, scene.camera, matrix @ Vector(c))
               for c in itertools.product((-1.0, 1.0), repeat=3)]
    x, y = max(corners, key=lambda p: (p[0] - centre[0]) ** 2 + (p[1] - centre[1]) ** 2)
    # 8 % of the way in from the corner: inside the plain cube, outside the rounded one.
    return int(x + 0.08 * (centre[0] - x)), int(y + 0.08 * (centre[1] - y)), centre


placements = [o.matrix_world.copy() for o in duplicates]
placements += [instancer.matrix_world @ m for m in placements]
probes = [outer_corner_pixels(cube, m) for m in placements]
mask = support.covered(image)
for x, y, (cx, cy) in probes:
    support.check(mask[int(cy), int(cx)], f"instance centre ({cx:.0f}, {cy:.0f}) not covered")
    support.check(not mask[y, x], f"pixel ({x}, {y}) near a cube corner is covered: not subdivided")

for obj in duplicates:
    obj.modifiers[0].show_render = False
plain = support.render_image(scene, "plain.exr")
stats = support.engine_stats()
support.check(stats["triangles"] == 12 * instances, f"without the modifier: {stats['triangles']} triangles")
plain_mask = support.covered(plain)
for x, y, _ in probes:
    support.check(plain_mask[y, x], f"pixel ({x}, {y}) not covered by the plain cube")
support.check(plain_mask.sum() > mask.sum(), "the plain cubes cover no more than the rounded ones")
print(f"evaluated geometry: {per_cube} x {instances} triangles exported, rounded corners seen")
