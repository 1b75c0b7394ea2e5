"""(b) A scene built here with known camera, light, transforms and colours renders through CELRAY
to the image celray itself renders from the equivalent JSON scene (written here, with the same
meshes as PLY files): at least 99.9 % of pixels within 1/255.

The two sides are specified independently: Blender gets location / axis-angle / scale, a camera
tracked at the target with a lens for the field of view, viewport colours and the panel's
settings; the JSON gets translate / rotate / scale, eye / target / up / fovy and the seed's uniforms.
"""

import json
import math
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
import celray  # noqa: E402

WIDTH, HEIGHT = 320, 240
EYE, TARGET, FOVY = (4.5, -5.0, 3.2), (0.0, 0.0, 0.4), 40.0
LIGHT = (3.0, -2.0, 6.0)
BACKGROUND = (0.2, 0.25, 0.3)


def sphere(segments=48, rings=24):
    """A unit latitude-longitude sphere as triangles, with its exact (radial) normals."""
    points = [(0.0, 0.0, 1.0)]
    for ring in range(1, rings):
        theta = math.pi * ring / rings
        for segment in range(segments):
            phi = 2.0 * math.pi * segment / segments
            points.append((math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)))
    points.append((0.0, 0.0, -1.0))
    south = len(points) - 1
    ring_start = lambda ring: 1 + (ring - 1) * segments  # noqa: E731
    triangles = []
    for s in range(segments):
        t = (s + 1) % segments
        triangles.append((0, ring_start(1) + s, ring_start(1) + t))
        for ring in range(1, rings - 1):
            a, b = ring_start(ring) + s, ring_start(ring) + t
            c, d = ring_start(ring + 1) + s, ring_start(ring + 1) + t
            triangles += [(a, c, d), (a, d, b)]
        triangles.append((ring_start(rings - 1) + s, south, ring_start(rings - 1) + t))
    positions = np.array(points, dtype=np.float32)
    normals = positions / np.linalg.norm(positions, axis=1, keepdims=True)
    return positions, np.array(triangles, dtype=np.int32), normals.astype(np.float32)


def flat_cube():
    """A cube of side 1 centred on the origin, four vertices per face and the face's normal."""
    positions, normals, triangles = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            normal = [0.0, 0.0, 0.0]
            normal[axis] = sign
            u, v = [a for a in range(3) if a != axis]
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = 0.5 * sign, 0.5 * du, 0.5 * dv
                positions.append(p)
                normals.append(normal)
            quad = [(base, base + 1, base + 2), (base, base + 2, base + 3)]
            # Wound counter-clockwise seen from outside.
            if (sign > 0) != ((axis == 1)):
                triangles += quad
            else:
                triangles += [(a, c, b) for a, b, c in quad]
    return (np.array(positions, np.float32), np.array(triangles, np.int32), np.array(normals, np.float32))


def ground():
    positions = np.array([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], np.float32)
    normals = np.tile(np.array([0, 0, 1], np.float32), (4, 1))
    return positions, np.array([(0, 1, 2), (0, 2, 3)], np.int32), normals


def write_ply(path, positions, triangles, normals):
    lines = ["ply", "format ascii 1.0", f"element vertex {len(positions)}"]
    lines += [f"property float {n}" for n in ("x", "y", "z", "nx", "ny", "nz")]
    lines += [f"element face {len(triangles)}", "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(f"{float(v):.9g}" for v in (*p, *n)) for p, n in zip(positions, normals)]
    lines += ["3 " + " ".join(str(int(i)) for i in t) for t in triangles]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def blender_object(name, positions, triangles, normals, smooth):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(positions.tolist(), [], triangles.tolist())
    mesh.polygons.foreach_set("use_smooth", [smooth] * len(mesh.polygons))
    if smooth:
        mesh.use_auto_smooth = True
        mesh.normals_split_custom_set_from_vertices(normals.tolist())
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.rotation_mode = 'AXIS_ANGLE'
    return obj


def place(obj, translate, degrees, axis, scale):
    obj.location = translate
    obj.rotation_axis_angle = (math.radians(degrees), *axis)
    obj.scale = (scale, scale, scale)
    return {"translate": list(translate), "rotate": [degrees, *axis], "scale": scale}


# A clean scene: the factory objects removed.
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.world.color = BACKGROUND
scene.celray.shadows = True
scene.celray.toon_preset = 'seed'
scene.celray.lines = False  # a new scene's default draws them (the cel look's)

json_objects = []
meshes = {"sphere": sphere(), "cube": flat_cube(), "ground": ground()}
for name, (positions, triangles, normals) in meshes.items():
    write_ply(support.temporary_path(f"{name}.ply"), positions, triangles, normals)

cube = blender_object("cube", *meshes["cube"], smooth=False)
green = bpy.data.materials.new("green")
green.diffuse_color = (0.2, 0.6, 0.3, 1.0)   # celray panel default: from the viewport colour
cube.data.materials.append(green)
json_objects.append({"mesh": "cube.ply", **place(cube, (1.2, -0.4, 0.5), 30.0, (0.0, 0.0, 1.0), 1.0),
                     "material": {"diffuseColor": [0.2, 0.6, 0.3], "ambientColor": [0.025, 0.075, 0.0375]}})

ball = blender_object("sphere", *meshes["sphere"], smooth=True)
red = bpy.data.materials.new("red")
red.diffuse_color = (0.1, 0.1, 0.9, 1.0)     # overridden by the panel's own colours
red.celray.source = 'PANEL'
red.celray.diffuse = (0.8, 0.3, 0.2)
red.celray.ambient = (0.1, 0.05, 0.05)
red.celray.shininess = 4.0
ball.data.materials.append(red)
json_objects.append({"mesh": "sphere.ply", **place(ball, (-0.8, 0.6, 0.7), 40.0, (1.0, 1.0, 0.0), 0.7),
                     "material": {"diffuseColor": [0.8, 0.3, 0.2], "ambientColor": [0.1, 0.05, 0.05],
                                  "shininess": 4.0}})

floor = blender_object("ground", *meshes["ground"], smooth=False)   # no material: Blender's grey
json_objects.append({"mesh": "ground.ply", **place(floor, (0.0, 0.0, 0.0), 0.0, (0.0, 0.0, 1.0), 3.0),
                     "material": {"diffuseColor": [0.8, 0.8, 0.8], "ambientColor": [0.1, 0.1, 0.1]}})

camera_data = bpy.data.cameras.new("camera")
camera_data.sensor_fit = 'VERTICAL'
camera_data.sensor_height = 24.0
camera_data.lens = 12.0 / math.tan(math.radians(FOVY / 2))
camera_data.clip_start, camera_data.clip_end = 0.1, 50.0
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
camera.location = EYE
camera.rotation_mode = 'QUATERNION'
camera.rotation_quaternion = (Vector(TARGET) - Vector(EYE)).to_track_quat('-Z', 'Y')
scene.camera = camera

light = bpy.data.objects.new("light", bpy.data.lights.new("light", 'POINT'))
scene.collection.objects.link(light)
light.location = LIGHT
light.data.energy = 2000.0
bpy.context.view_layer.update()

# celray's intensity by the README's rule, worked out here from Blender's own bounding boxes: the
# value Power / (4 pi^2 d^2) at the centre of the objects' box, over the factory light's 1000 W at
# its distance from the factory cube.
corners = [obj.matrix_world @ Vector(c) for obj in (cube, ball, floor) for c in obj.bound_box]
centre = Vector([(min(c[i] for c in corners) + max(c[i] for c in corners)) / 2 for i in range(3)])
factory = Vector((4.076245307922363, 1.0054539442062378, 5.903861999511719))
intensity = (2000.0 / (Vector(LIGHT) - centre).length_squared) / (1000.0 / factory.length_squared)

json_scene = {
    "image": {"width": WIDTH, "height": HEIGHT, "background": list(BACKGROUND)},
    "camera": {"eye": list(EYE), "target": list(TARGET), "up": [0, 0, 1], "fovy": FOVY,
               "near": 0.1, "far": 50.0},
    "lights": [{"type": "point", "position": list(LIGHT), "intensity": intensity}],
    "toon": {"preset": "seed"},
    "shadows": True,
    "objects": json_objects,
}
json_path = support.temporary_path("scene.json")
with open(json_path, "w") as f:
    json.dump(json_scene, f, indent=1)

from_blender = support.render_image(scene)
stats = support.engine_stats()
support.check(not stats["warnings"], f"unexpected warnings {stats['warnings']}")
expected_triangles = sum(len(m[1]) for m in meshes.values())
support.check(stats["triangles"] == expected_triangles,
              f"exported {stats['triangles']} triangles, the meshes have {expected_triangles}")

reference = celray.render(celray.load_scene(json_path))
support.check(reference.shape == from_blender.shape, f"shapes {reference.shape} vs {from_blender.shape}")
difference = np.abs(from_blender[..., :3] - reference[..., :3]).max(axis=2)
within = float(np.mean(difference <= 1.0 / 255.0))
colours = len(np.unique(np.round(reference[..., :3], 4).reshape(-1, 3), axis=0))
print(f"scene vs JSON: {within * 100:.4f} % of pixels within 1/255, max difference "
      f"{difference.max():.4g}, {colours} colours in the reference")
support.check(colours >= 8, f"the reference image shows only {colours} colours")
support.check(within >= 0.999, f"only {within * 100:.3f} % of pixels within 1/255 of celray's own render")

# The panel's other settings reach celray as the scene file's keys do: feature lines, the silhouette
# line off, custom bands, anti-aliasing.
scene.celray.lines = True
scene.celray.line_width = 1.5
scene.celray.line_kinds = {'outline', 'crease'}
scene.celray.line_crease_angle = 40.0
scene.celray.silhouette_line = False
scene.celray.use_custom_toon = True
scene.celray.band_threshold = 0.35
scene.celray.samples = 2
json_scene["lines"] = {"width": 1.5, "kinds": ["outline", "crease"], "creaseAngle": 40.0}
json_scene["toon"] = {"preset": "seed", "silhouetteLine": False, "bandThreshold": 0.35}
json_scene["image"]["samples"] = 2
with open(json_path, "w") as f:
    json.dump(json_scene, f, indent=1)
from_blender = support.render_image(scene, "lines.exr")
reference = celray.render(celray.load_scene(json_path))
difference = np.abs(from_blender[..., :3] - reference[..., :3]).max(axis=2)
within = float(np.mean(difference <= 1.0 / 255.0))
line_pixels = int(np.count_nonzero(reference[..., :3].max(axis=2) < 0.01))
print(f"with lines: {within * 100:.4f} % of pixels within 1/255, {line_pixels} line pixels")
support.check(line_pixels > 200, f"only {line_pixels} black line pixels")
support.check(within >= 0.999, f"with lines only {within * 100:.3f} % of pixels within 1/255")

# "As celray's PNG": under the Standard view transform, Blender's PNG holds celray's own PNG.
scene.celray.color_output = 'DISPLAY'
scene.view_settings.view_transform = 'Standard'
scene.view_settings.look = 'None'
scene.render.dither_intensity = 0.0
scene.render.image_settings.file_format = 'PNG'
scene.render.image_settings.color_depth = '8'
scene.render.image_settings.color_mode = 'RGB'
blender_png = support.temporary_path("display.png")
scene.render.filepath = blender_png
support.check(bpy.ops.render.render(write_still=True) == {'FINISHED'}, "PNG render failed")
celray_png = support.temporary_path("celray.png")
celray.write_image(reference, celray_png)
ours = np.round(support.read_image(blender_png)[..., :3] * 255)
theirs = np.round(support.read_image(celray_png)[..., :3] * 255)
within = float(np.mean(np.abs(ours - theirs).max(axis=2) <= 1))
print(f"as celray's PNG: {within * 100:.4f} % of 8-bit pixels within 1")
support.check(within >= 0.999, f"Blender's PNG and celray's differ: {within * 100:.3f} % within 1/255")
