"""Blender's own Freestyle lines of a mesh file, seen by a camera given as celray's eye / target /
up / fovy, as a mask of line pixels: the reference celray's line art is measured against.

The mesh is imported with no axis conversion (file coordinates are Blender's world coordinates,
as they are celray's) and welded by exact position, as celray's `weld` does, so Freestyle sees the
same topology. It gets a plain white emission material under a white world, and Freestyle draws
only the visible silhouette, border, contour and external contour in black at a known thickness;
Cycles renders it (it needs no GPU or display), so a pixel is a line pixel where it is dark.
"""

import math

import bmesh
import bpy
import numpy as np
from mathutils import Matrix, Vector

# The edge types measured (Freestyle's names); every other type is switched off.
EDGE_TYPES = ("silhouette", "border", "contour", "external_contour")
OTHER_EDGE_TYPES = ("crease", "ridge_valley", "suggestive_contour", "material_boundary", "edge_mark")


def look_at_matrix(eye, target, up):
    """The camera's world matrix for glm::lookAt(eye, target, up): Blender's camera looks down its
    local -Z with +Y up, so its axes are (right, true up, -forward) at the eye."""
    eye, target, up = Vector(eye), Vector(target), Vector(up)
    forward = (target - eye).normalized()
    right = forward.cross(up).normalized()
    true_up = right.cross(forward)
    return Matrix(((right.x, true_up.x, -forward.x, eye.x),
                   (right.y, true_up.y, -forward.y, eye.y),
                   (right.z, true_up.z, -forward.z, eye.z),
                   (0.0, 0.0, 0.0, 1.0)))


def empty_scene(width, height):
    """A factory-empty scene rendering at width x height, 100 %, square pixels."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
    return scene


def import_welded(path):
    """The mesh file as one object in its own coordinates, welded by exact position, smooth shaded."""
    before = set(bpy.data.objects)
    if path.lower().endswith(".obj"):
        # forward Y, up Z: Blender's own axes, so the importer converts nothing.
        bpy.ops.wm.obj_import(filepath=path, forward_axis='Y', up_axis='Z')
    elif path.lower().endswith(".ply"):
        bpy.ops.import_mesh.ply(filepath=path)  # 3.4's PLY importer keeps the file's axes
    else:
        raise ValueError(f"{path}: only .obj and .ply are imported here")
    imported = [o for o in bpy.data.objects if o not in before and o.type == 'MESH']
    if len(imported) != 1:
        raise ValueError(f"{path}: expected one mesh object, the importer made {len(imported)}")
    obj = imported[0]
    if obj.matrix_world != Matrix.Identity(4):
        raise ValueError(f"{path}: the importer placed the object at {obj.matrix_world}, not at the identity")
    mesh = bmesh.new()
    mesh.from_mesh(obj.data)
    # A distance far under any edge of these models: only exactly coincident vertices merge.
    bmesh.ops.remove_doubles(mesh, verts=mesh.verts, dist=1e-9)
    mesh.to_mesh(obj.data)
    mesh.free()
    for polygon in obj.data.polygons:
        polygon.use_smooth = True
    return obj


def white_look(scene, obj):
    """A white emission material under a white world, shown as is (Standard view transform), so
    the image is white wherever Freestyle drew no line."""
    world = bpy.data.worlds.new("white")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    scene.world = world
    material = bpy.data.materials.new("white")
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    output = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(emission.outputs["Emission"], output.inputs["Surface"])
    obj.data.materials.clear()
    obj.data.materials.append(material)
    scene.view_settings.view_transform = 'Standard'
    scene.view_settings.look = 'None'
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0


def add_camera(scene, eye, target, up, fovy, near, far):
    """A perspective camera equal to celray's Camera(eye, target, up, fovy, near, far): the
    vertical field of view is fovy whatever the aspect (sensor fit VERTICAL, as glm::perspective)."""
    data = bpy.data.cameras.new("camera")
    data.type = 'PERSP'
    data.sensor_fit = 'VERTICAL'
    data.angle_y = math.radians(fovy)
    data.shift_x = data.shift_y = 0.0
    data.clip_start, data.clip_end = near, far
    camera = bpy.data.objects.new("camera", data)
    scene.collection.objects.link(camera)
    camera.matrix_world = look_at_matrix(eye, target, up)
    scene.camera = camera
    return camera


def freestyle_lines(scene, thickness):
    """Freestyle on, one line set: visible edges of EDGE_TYPES only, black, `thickness` pixels
    wide centred on the edge, in absolute pixels (not scaled by the resolution)."""
    scene.render.use_freestyle = True
    scene.render.line_thickness_mode = 'ABSOLUTE'
    scene.render.line_thickness = 1.0
    settings = bpy.context.view_layer.freestyle_settings
    settings.mode = 'EDITOR'
    settings.use_smoothness = False
    settings.use_culling = False
    settings.as_render_pass = False
    line_set = settings.linesets[0] if len(settings.linesets) else settings.linesets.new("lines")
    for other in list(settings.linesets)[1:]:
        other.show_render = False
    line_set.show_render = True
    line_set.select_by_visibility = True
    line_set.visibility = 'VISIBLE'
    line_set.select_by_edge_types = True
    line_set.select_by_face_marks = line_set.select_by_collection = line_set.select_by_image_border = False
    for kind in EDGE_TYPES:
        setattr(line_set, "select_" + kind, True)
    for kind in OTHER_EDGE_TYPES:
        setattr(line_set, "select_" + kind, False)
    style = bpy.data.linestyles.new("black")
    style.color = (0.0, 0.0, 0.0)
    style.alpha = 1.0
    style.thickness = thickness
    style.thickness_position = 'CENTER'
    line_set.linestyle = style


def render_cycles(scene, path, samples):
    """Render with Cycles on the CPU (no denoiser: Debian's build has none) and read the image
    back as float32 (H, W, 4), rows top-down as celray's."""
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.seed = 0
    scene.render.film_transparent = False
    settings = scene.render.image_settings
    settings.file_format, settings.color_depth, settings.color_mode = 'OPEN_EXR', '32', 'RGBA'
    scene.render.filepath = path
    scene.render.use_file_extension = False
    result = bpy.ops.render.render(write_still=True)
    if result != {'FINISHED'}:
        raise RuntimeError(f"the render operator returned {result}")
    image = bpy.data.images.load(path, check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    return pixels.reshape(height, width, 4)[::-1].copy()


def freestyle_ink(mesh_path, camera, width, height, thickness, exr_path, samples=4):
    """Freestyle's line ink of mesh_path (0 white to 1 black, float32 (H, W)) and the Blender
    camera object it was seen by. `camera` holds celray's eye, target, up, fovy, near, far."""
    scene = empty_scene(width, height)
    obj = import_welded(mesh_path)
    white_look(scene, obj)
    blender_camera = add_camera(scene, **camera)
    freestyle_lines(scene, thickness)
    rgba = render_cycles(scene, exr_path, samples)
    luminance = rgba[..., :3] @ np.array([0.2126, 0.7152, 0.0722], dtype=np.float32)
    return np.clip(1.0 - luminance, 0.0, 1.0), blender_camera
