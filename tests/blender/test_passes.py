"""celray's passes are Blender's: update_render_passes registers them on the view layer, so with
Blender's own toggles (Z, Normal, Object and Material Index, Shadow, Cryptomatte) and the view
layer's celray toggles (line and line per kind, band, intensity) each one is in the render result,
the compositor's Render Layers node offers it, and the multilayer EXR holds it (with the
Cryptomatte manifest under the view layer's name); a toggle turned off removes its pass."""

import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
import celray  # noqa: E402

scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y = 96, 64
scene.render.resolution_percentage = 100
scene.celray.shadows = True
scene.render.film_transparent = True  # Combined.A: the coverage the checks below compare with
cube = bpy.data.objects["Cube"]
cube.pass_index = 7
material = bpy.data.materials["Material"]
material.pass_index = 3
layer = scene.view_layers[0]
for toggle in ("use_pass_z", "use_pass_normal", "use_pass_object_index", "use_pass_material_index",
               "use_pass_shadow", "use_pass_cryptomatte_object", "use_pass_cryptomatte_material"):
    setattr(layer, toggle, True)
layer.pass_cryptomatte_depth = 2
layer.celray.use_pass_line = True
layer.celray.line_kinds = {'outline', 'crease'}
layer.celray.use_pass_band = True
layer.celray.use_pass_intensity = True
expected = ["Depth", "Normal", "IndexOB", "IndexMA", "Shadow", "Line", "Line Outline", "Line Crease", "Band",
            "Intensity", "CryptoObject00", "CryptoMaterial00"]

# The compositor sees them: the Render Layers node's outputs.
scene.use_nodes = True
render_layers = next(n for n in scene.node_tree.nodes if n.bl_idname == 'CompositorNodeRLayers')
outputs = [s.name for s in render_layers.outputs if s.enabled]
missing = [name for name in expected if name not in outputs]
support.check(not missing, f"the Render Layers node lacks {missing}: {outputs}")

# The multilayer EXR holds them.
path = support.temporary_path("passes.exr")
settings = scene.render.image_settings
settings.file_format = 'OPEN_EXR_MULTILAYER'
settings.color_depth = '32'
scene.render.filepath = path
scene.render.use_file_extension = False
support.check(bpy.ops.render.render(write_still=True) == {'FINISHED'}, "render failed")
stats = support.engine_stats()
support.check(stats and stats["passes"] == expected, f"rendered passes {stats.get('passes')}")
channels = celray.read_passes(path)
names = sorted(channels)
for name, parts in (("Depth", ["Z"]), ("Normal", list("XYZ")), ("IndexOB", ["X"]), ("IndexMA", ["X"]),
                    ("Line", ["X"]), ("Line Outline", ["X"]), ("Band", ["X"]), ("Intensity", ["X"]),
                    ("Shadow", ["X"]), ("CryptoObject00", list("RGBA")), ("CryptoMaterial00", list("RGBA"))):
    for part in parts:
        key = f"{layer.name}.{name}.{part}"
        support.check(key in channels, f"{key} is not in the EXR: {names}")


def plane(name):
    return np.asarray(channels[f"{layer.name}.{name}"])


index = plane("IndexOB.X")
covered = plane("Combined.A") > 0.5
support.check(np.all(index[covered] == 7) and np.all(index[~covered] == 0), "IndexOB is not the cube's pass index")
support.check(np.all(plane("IndexMA.X")[covered] == 3), "IndexMA is not the material's pass index")
depth = plane("Depth.Z")
support.check(np.all(depth[~covered] >= 1e9) and 5 < np.median(depth[covered]) < 15,
              f"Depth: {np.median(depth[covered])}")
normal = np.stack([plane(f"Normal.{a}") for a in "XYZ"], axis=-1)[covered]
up = np.count_nonzero(np.all(np.abs(normal - (0, 0, 1)) < 1e-3, axis=1))
support.check(up > 50, f"world-space normals: the top face's (0, 0, 1) on only {up} pixels")
support.check(plane("Line.X").max() > 0.5 and plane("Line Outline.X").max() > 0.5, "no line coverage")
support.check(len(np.unique(plane("Band.X")[covered])) >= 2, "the band pass shows one band")
support.check(plane("Intensity.X")[covered].max() > 0.3, "no intensity")
support.check(np.any(plane("CryptoObject00.G")[covered] > 0.5), "no Cryptomatte coverage")
from celray_toon.view_layer_passes import manifest_names, murmur3_32  # noqa: E402
manifests = manifest_names(stats["metadata"])
support.check(manifests.get(f"{layer.name}.CryptoObject") == {"Cube": f"{murmur3_32(b'Cube'):08x}"}
              and "Material" in manifests.get(f"{layer.name}.CryptoMaterial", {}), f"manifests {manifests}")
# The EXR's header has them as Cycles' files do (the compositor's Cryptomatte node reads these keys).
header = {}
celray.read_passes(path, header=header)
in_file = manifest_names({k: v for k, v in header.items() if k.startswith("cryptomatte/")})
support.check(in_file == manifests, f"the EXR's Cryptomatte attributes {in_file}, the render's {manifests}")

# The compositor's own Cryptomatte node picks the cube by its name from these passes and manifests:
# its matte covers the pixels the Object Index pass gives the cube.
cube_pixels = index == 7
tree = scene.node_tree
composite = next(n for n in tree.nodes if n.bl_idname == 'CompositorNodeComposite')
matte_node = tree.nodes.new('CompositorNodeCryptomatteV2')
matte_node.source, matte_node.scene, matte_node.matte_id = 'RENDER', scene, "Cube"
tree.links.new(render_layers.outputs["Image"], matte_node.inputs["Image"])
tree.links.new(matte_node.outputs["Matte"], composite.inputs["Image"])
matte_path = support.temporary_path("matte.exr")
settings.file_format = 'OPEN_EXR'
scene.render.filepath = matte_path
support.check(bpy.ops.render.render(write_still=True) == {'FINISHED'}, "render failed")
matte = support.read_image(matte_path)[..., 0]
agree = float(np.mean((matte > 0.5) == cube_pixels))
support.check(cube_pixels.sum() > 100 and agree > 0.99,
              f"the Cryptomatte node's matte agrees with the cube's pixels on {agree * 100:.2f} %")
tree.nodes.remove(matte_node)
tree.links.new(render_layers.outputs["Image"], composite.inputs["Image"])
settings.file_format = 'OPEN_EXR_MULTILAYER'
scene.render.filepath = path

# Blender's own toggle switches its pass off.
layer.use_pass_normal = False
layer.celray.use_pass_band = False
support.check(bpy.ops.render.render(write_still=True) == {'FINISHED'}, "render failed")
channels = celray.read_passes(path)
support.check(not any(".Normal." in k or ".Band." in k for k in channels), f"switched-off passes remain: {sorted(channels)}")
print(f"passes: {expected} in the result, the compositor and the EXR ({len(names)} channels)")
