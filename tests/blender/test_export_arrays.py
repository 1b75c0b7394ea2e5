"""The add-on's export without celray: every triangle corner carries exactly its loop's position,
split normal and UV; vertices are split only where corners differ; and the exported camera
matrices project world points where Blender's own camera code does, for every sensor fit, with
shift, portrait and landscape frames and a non-square pixel aspect."""

import itertools
import os
import sys

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402
from celray_toon import light_export, camera_export, mesh_export, scene_export  # noqa: E402


def loop_data(mesh):
    mesh.calc_normals_split()
    mesh.calc_loop_triangles()
    corners = np.array([list(t.loops) for t in mesh.loop_triangles])
    positions = np.array([mesh.vertices[mesh.loops[l].vertex_index].co[:] for l in corners.ravel()])
    normals = np.array([mesh.loops[l].normal[:] for l in corners.ravel()])
    uvs = None
    if mesh.uv_layers.active is not None:
        uvs = np.array([mesh.uv_layers.active.data[l].uv[:] for l in corners.ravel()])
    return positions, normals, uvs


def check_mesh(name, mesh, expect_vertices=None):
    arrays = mesh_export.mesh_arrays(mesh)
    positions, normals, uvs = loop_data(mesh)
    corners = arrays.triangles.ravel()
    support.check(arrays.triangle_count == len(mesh.loop_triangles), f"{name}: triangle count")
    support.check(np.array_equal(arrays.positions[corners], positions.astype(np.float32)), f"{name}: positions")
    support.check(np.array_equal(arrays.normals[corners], normals.astype(np.float32)), f"{name}: normals")
    if uvs is not None:
        support.check(np.array_equal(arrays.uvs[corners], uvs.astype(np.float32)), f"{name}: uvs")
    # No two output vertices carry the same data: the split is minimal.
    rows = [arrays.positions, arrays.normals] + ([arrays.uvs] if arrays.uvs is not None else [])
    data = np.concatenate(rows, axis=1)
    support.check(len(np.unique(data, axis=0)) == len(data), f"{name}: duplicated vertices")
    support.check(len(np.unique(corners)) == len(arrays.positions), f"{name}: unused vertices")
    if expect_vertices is not None:
        support.check(len(arrays.positions) == expect_vertices,
                      f"{name}: {len(arrays.positions)} vertices, expected {expect_vertices}")
    slots = np.array([t.material_index for t in mesh.loop_triangles])
    support.check(np.array_equal(arrays.slots, slots), f"{name}: material slots")
    return arrays


for obj in list(bpy.data.objects):
    if obj.type == 'MESH':
        bpy.data.objects.remove(obj)

# Smooth, no UVs: one vertex per Blender vertex.
bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
ico = bpy.context.active_object
bpy.ops.object.shade_smooth()
ico.data.uv_layers.remove(ico.data.uv_layers[0])
check_mesh("smooth icosphere", ico.data, expect_vertices=len(ico.data.vertices))
# Half its faces flat (no auto smooth): smooth corners keep the vertex normal, flat ones the face's.
for polygon in ico.data.polygons:
    polygon.use_smooth = polygon.index % 2 == 0
check_mesh("half-flat icosphere", ico.data)

# Flat cube with UVs: one vertex per face corner (24).
bpy.ops.mesh.primitive_cube_add()
check_mesh("flat cube", bpy.context.active_object.data, expect_vertices=24)

# Smooth UV sphere with a seam and auto-smooth sharp edges, two material slots.
bpy.ops.mesh.primitive_uv_sphere_add(segments=24, ring_count=12)
uv_sphere = bpy.context.active_object
bpy.ops.object.shade_smooth()
uv_sphere.data.use_auto_smooth = True
uv_sphere.data.auto_smooth_angle = 0.3
for polygon in uv_sphere.data.polygons:
    polygon.material_index = polygon.index % 2
check_mesh("uv sphere", uv_sphere.data)

# Camera matrices against Blender's projection of points, in several frames.
scene = bpy.context.scene
camera = scene.camera
points = [Vector(p) for p in itertools.product((-1.5, 0.0, 1.5), repeat=3)]
cases = [(fit, w, h, shift, aspect)
         for fit in ('AUTO', 'HORIZONTAL', 'VERTICAL')
         for w, h in ((320, 180), (180, 320))
         for shift in ((0.0, 0.0), (0.15, -0.1))
         for aspect in ((1.0, 1.0), (1.0, 2.0))]
for fit, width, height, shift, aspect in cases:
    camera.data.sensor_fit = fit
    camera.data.shift_x, camera.data.shift_y = shift
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x, scene.render.pixel_aspect_y = aspect
    depsgraph = bpy.context.evaluated_depsgraph_get()
    view, projection = camera_export.camera_matrices(depsgraph, camera.evaluated_get(depsgraph), width, height)
    for point in points:
        clip = projection @ view @ np.array([*point, 1.0])
        ndc = clip[:3] / clip[3]
        expected = world_to_camera_view(scene, camera, point)
        got = ((ndc[0] + 1) / 2, (ndc[1] + 1) / 2)
        support.check(abs(got[0] - expected.x) < 1e-5 and abs(got[1] - expected.y) < 1e-5,
                      f"{fit} {width}x{height} shift {shift} aspect {aspect}: {tuple(point)} at {got}, "
                      f"Blender: {tuple(expected)[:2]}")

# Lights: a sun is a direction (its local -Z), a spot keeps its cone, every light is exported, the
# brightest is the key light unless one is toggled as the key, an area light is a spot with a warning.
def exported_lights():
    depsgraph = bpy.context.evaluated_depsgraph_get()
    warnings = []
    return light_export.export_lights(depsgraph, (0.0, 0.0, 0.0), np.identity(4), warnings), warnings


for obj in [o for o in bpy.data.objects if o.type == 'LIGHT']:
    bpy.data.objects.remove(obj)
lights, warnings = exported_lights()
support.check(len(lights) == 1 and lights[0]["type"] == "point" and "no light" in warnings[0],
              f"no light: {lights}, {warnings}")
spot = bpy.data.objects.new("b spot", bpy.data.lights.new("spot", 'SPOT'))
scene.collection.objects.link(spot)
spot.location = (1.0, 2.0, 2.0)
spot.data.energy = 900.0
spot.data.spot_size = np.radians(60.0)
spot.data.spot_blend = 0.5
bpy.context.view_layer.update()
lights, warnings = exported_lights()
expected = 900.0 / (4 * np.pi ** 2 * 9.0) / light_export.REFERENCE_VALUE
support.check(len(lights) == 1 and not warnings and lights[0]["type"] == "spot"
              and np.allclose(lights[0]["position"], (1, 2, 2)) and np.allclose(lights[0]["direction"], (0, 0, -1))
              and abs(lights[0]["outer_angle"] - 30.0) < 1e-6 and abs(lights[0]["inner_angle"] - 15.0) < 1e-6
              and abs(lights[0]["intensity"] - expected) < 1e-9, f"spot: {lights}, {warnings}")
sun = bpy.data.objects.new("c sun", bpy.data.lights.new("sun", 'SUN'))
scene.collection.objects.link(sun)
sun.rotation_euler = (0.5, 0.0, 0.0)   # about X: -Z turns towards +Y
sun.data.energy = 3.0  # a sun's Strength
bpy.context.view_layer.update()
lights, warnings = exported_lights()
support.check(len(lights) == 2 and lights[0]["type"] == "directional" and lights[0]["key"]
              and np.allclose(lights[0]["direction"], (0.0, np.sin(0.5), -np.cos(0.5)), atol=1e-6)
              and "key" not in lights[1], f"sun, the brightest, is the key light: {lights}")
spot.data.celray.key = True
bpy.context.view_layer.update()
lights, warnings = exported_lights()
support.check(lights[0]["type"] == "spot" and lights[0]["key"], f"the toggled key light comes first: {lights}")
area = bpy.data.objects.new("d area", bpy.data.lights.new("area", 'AREA'))
scene.collection.objects.link(area)
bpy.context.view_layer.update()
lights, warnings = exported_lights()
support.check(len(lights) == 3 and any("area light 'd area'" in w for w in warnings), f"area: {lights} {warnings}")

camera.data.type = 'ORTHO'
camera.data.ortho_scale = 5.0
# The frame loop above left a shift, a sensor fit and a pixel aspect set: back to the plain camera.
camera.data.sensor_fit = 'AUTO'
camera.data.shift_x = camera.data.shift_y = 0.0
scene.render.resolution_x, scene.render.resolution_y = 320, 180
scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
depsgraph = bpy.context.evaluated_depsgraph_get()
_, ortho = camera_export.camera_matrices(depsgraph, camera, 320, 180)
blender_ortho = np.array(camera.calc_matrix_camera(depsgraph, x=320, y=180), dtype=np.float64)
support.check(np.allclose(ortho, blender_ortho) and np.allclose(ortho[3], (0, 0, 0, 1)),
              f"orthographic projection differs from Blender's: {ortho}")
# AUTO sensor fit: ortho_scale spans the wider side, here the width (2 / P[0][0] world units).
support.check(abs(2.0 / ortho[0, 0] - 5.0) < 1e-4, f"ortho_scale not the view's width: {ortho}")
camera.data.type = 'PANO'
try:
    camera_export.camera_matrices(bpy.context.evaluated_depsgraph_get(), camera, 320, 180)
except camera_export.CameraExportError as error:
    support.check("perspective and orthographic" in str(error), f"unclear message: {error}")
else:
    raise AssertionError("a panoramic camera was accepted")
print(f"export arrays: meshes split exactly, camera matches Blender in {len(cases)} frames")

# The smooth-mesh shortcut (no per-corner arrays) gives the per-corner path's arrays exactly, and
# is refused where corners may differ (a flat face) or a vertex is loose.
bpy.ops.mesh.primitive_uv_sphere_add(segments=24, ring_count=12, location=(0.0, 0.0, 5.0))
ball = bpy.context.object
bpy.ops.object.shade_smooth()
while ball.data.uv_layers:
    ball.data.uv_layers.remove(ball.data.uv_layers[0])
ball.data.materials.append(bpy.data.materials.new("second"))
ball.data.materials.append(bpy.data.materials.new("third"))
ball.data.polygons[5].material_index = 1
bpy.context.view_layer.update()
evaluated = ball.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
shortcut = mesh_export.mesh_arrays(evaluated, True, None)
general = mesh_export.mesh_arrays(evaluated, True, None, shortcut=False)
for field in ("positions", "triangles", "normals", "slots"):
    a, b = getattr(shortcut, field), getattr(general, field)
    support.check(a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b),
                  f"smooth shortcut's {field} differ from the per-corner path's")
support.check(shortcut.uvs is None and general.uvs is None, "uvs without a UV map")
support.check(mesh_export._smooth_without_corners(evaluated, True, None, len(evaluated.vertices),
                                                  len(evaluated.loop_triangles)) is not None, "shortcut not taken")
ball.data.polygons[3].use_smooth = False
ball.data.vertices.add(1)  # a loose vertex too
bpy.context.view_layer.update()
evaluated = ball.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
evaluated.calc_loop_triangles()
support.check(mesh_export._smooth_without_corners(evaluated, True, None, len(evaluated.vertices),
                                                  len(evaluated.loop_triangles)) is None, "shortcut taken on a flat face")
print("export arrays: the smooth shortcut equals the per-corner path")
