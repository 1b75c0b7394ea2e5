"""The EXR `celray render --aov` writes (celray's own writer, not OpenImageIO's) reads in Blender as
a compositor reads it: the Image node offers its layers, and Blender's own Cryptomatte node, given
the file and an object's name from its manifest, mattes the pixels the objectId pass gives that
object."""

import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
import celray  # noqa: E402

repository = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scene_file = celray.load_scene(os.path.join(repository, "scenes", "default.json"))
scene_file.width, scene_file.height = 160, 90
path = support.temporary_path("celray_passes.exr")
celray.render_passes(scene_file, path=path)
passes = celray.read_passes(path)
object_ids = passes["objectId"]

image = bpy.data.images.load(path)
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y = 160, 90
scene.render.resolution_percentage = 100
scene.use_nodes = True
tree = scene.node_tree
image_node = tree.nodes.new('CompositorNodeImage')
image_node.image = image
support.check(image.type == 'MULTILAYER', f"Blender reads the passes as {image.type}, not a multilayer EXR")
outputs = [s.name for s in image_node.outputs]
for layer in ("Depth", "N", "CryptoObject00", "CryptoMaterial00"):
    support.check(layer in outputs, f"the Image node lacks {layer}: {outputs}")

composite = next(n for n in tree.nodes if n.bl_idname == 'CompositorNodeComposite')
matte_node = tree.nodes.new('CompositorNodeCryptomatteV2')
matte_node.source, matte_node.image = 'IMAGE', image
support.check(matte_node.layer_name == 'CryptoObject', f"the Cryptomatte node's layer is {matte_node.layer_name}")
tree.links.new(image_node.outputs["Combined"], matte_node.inputs["Image"])
tree.links.new(matte_node.outputs["Matte"], composite.inputs["Image"])
for index in (0, 1):
    matte_node.matte_id = f"object{index}"
    matte_path = support.temporary_path(f"matte{index}.exr")
    settings = scene.render.image_settings
    settings.file_format, settings.color_depth = 'OPEN_EXR', '32'
    scene.render.filepath = matte_path
    scene.render.use_file_extension = False
    support.check(bpy.ops.render.render(write_still=True) == {'FINISHED'}, "render failed")
    matte = support.read_image(matte_path)[..., 0]
    pixels = object_ids == index
    agree = float(np.mean((matte > 0.5) == pixels))
    print(f"object{index}: {int(pixels.sum())} pixels, the Cryptomatte node's matte agrees on {agree * 100:.2f} %")
    support.check(pixels.sum() > 50 and agree > 0.99, f"object{index}'s matte agrees with its objectId pixels on {agree * 100:.2f} %")
