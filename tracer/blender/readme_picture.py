"""Makes tracer/blender/celray_beside_eevee.png, the README's Blender picture: one small scene made
here (a ground plane, a cube, a sphere, a torus and Suzanne, a sun, a camera), rendered by CELRAY
(`cel` with its lines, the add-on's defaults) on the left and by EEVEE with a Line Art object on the
right, from the same camera and light, side by side.

    BLENDER_USER_SCRIPTS=build/tracer/blender/scripts PYTHONPATH=build/python \\
      blender -b --factory-startup --python-use-system-env --addons celray_toon \\
              --python tracer/blender/readme_picture.py -- [--out tracer/blender/celray_beside_eevee.png]
"""

import argparse
import math
import os
import sys
import tempfile

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import benchmark  # noqa: E402  (add_line_art)

WIDTH, HEIGHT = 400, 250


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="readme_picture.py")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                      "celray_beside_eevee.png"))
    parser.add_argument("--eevee-samples", type=int, default=16)
    return parser.parse_args(argv)


def principled(name, colour):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (*colour, 1.0)
    material.diffuse_color = (*colour, 1.0)
    return material


def build_scene():
    scene = bpy.context.scene
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    def place(obj, material):
        obj.data.materials.append(material)
        return obj
    bpy.ops.mesh.primitive_plane_add(size=12.0, location=(0.0, 0.0, 0.0))
    place(bpy.context.object, principled("Ground", (0.55, 0.6, 0.5)))
    bpy.ops.mesh.primitive_cube_add(size=1.4, location=(-1.9, 0.4, 0.7), rotation=(0.0, 0.0, math.radians(25)))
    place(bpy.context.object, principled("Red", (0.8, 0.12, 0.08)))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.8, location=(0.0, 1.2, 0.8), segments=48, ring_count=24)
    bpy.ops.object.shade_smooth()
    place(bpy.context.object, principled("Blue", (0.12, 0.3, 0.8)))
    bpy.ops.mesh.primitive_torus_add(major_radius=0.7, minor_radius=0.25, location=(1.9, 0.3, 0.25))
    bpy.ops.object.shade_smooth()
    place(bpy.context.object, principled("Yellow", (0.85, 0.65, 0.1)))
    bpy.ops.mesh.primitive_monkey_add(size=1.1, location=(0.1, -1.0, 0.75), rotation=(0.0, 0.0, math.radians(-20)))
    bpy.ops.object.shade_smooth()
    bpy.context.object.modifiers.new("smooth", 'SUBSURF').render_levels = 1
    place(bpy.context.object, principled("White", (0.85, 0.85, 0.85)))
    bpy.ops.object.light_add(type='SUN', location=(3.0, -4.0, 6.0), rotation=(math.radians(40), 0.0, math.radians(35)))
    bpy.context.object.data.energy = 0.6  # celray intensity 1.24 by the add-on's light rule
    bpy.ops.object.camera_add(location=(0.0, -7.5, 4.2), rotation=(math.radians(63), 0.0, 0.0))
    scene.camera = bpy.context.object
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = WIDTH, HEIGHT, 100
    scene.view_settings.view_transform = 'Standard'
    scene.world.color = (0.75, 0.8, 0.9)  # celray's background
    scene.world.use_nodes = True         # EEVEE's: the same colour, lighting the scene as a sky
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.75, 0.8, 0.9, 1.0)
    scene.celray.shadows = True
    return scene


def render_to_array(scene, path):
    scene.render.filepath = path
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    result = bpy.ops.render.render(write_still=True)
    if result != {'FINISHED'}:
        raise SystemExit(f"readme_picture: {scene.render.engine} render returned {result}")
    image = bpy.data.images.load(path, check_existing=False)
    pixels = np.empty(WIDTH * HEIGHT * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return np.round(pixels.reshape(HEIGHT, WIDTH, 4)[::-1, :, :3] * 255.0).astype(np.uint8)


def main():
    options = arguments()
    scene = build_scene()
    folder = tempfile.mkdtemp(prefix="celray-readme-")
    scene.render.engine = 'CELRAY'
    scene.celray.color_output = 'DISPLAY'  # celray's own PNG values under Blender's Standard view
    ours = render_to_array(scene, os.path.join(folder, "celray.png"))
    benchmark.add_line_art(scene)
    scene.render.engine = 'BLENDER_EEVEE'
    scene.eevee.taa_render_samples = options.eevee_samples
    eevee = render_to_array(scene, os.path.join(folder, "eevee.png"))
    gap = np.full((HEIGHT, 4, 3), 255, dtype=np.uint8)
    import celray
    celray.write_image(np.ascontiguousarray(np.concatenate([ours, gap, eevee], axis=1)), options.out)
    print(f"readme_picture: wrote {options.out} ({os.path.getsize(options.out)} bytes)")


main()
