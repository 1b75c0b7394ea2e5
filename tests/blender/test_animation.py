"""`blender -a` through the kept scene: a 3-frame animation of a moving cube (keyframed location)
over a ground plane, rendered by a child `blender -b file.blend -E CELRAY -a`, equals three
single-frame renders pixel for pixel; the child's log says frame 1 built the scene and frames 2-3
refit it with no mesh exported. A fourth frame whose mesh changes (a shape key animated) rebuilds,
exporting only that mesh. Twice: without Persistent Data (the meshes' fingerprints decide) and
with it (the kept depsgraph's updates do)."""

import os
import re
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 200, 120, 100
bpy.ops.mesh.primitive_plane_add(size=8.0, location=(0.0, 0.0, -1.0))
cube = bpy.data.objects["Cube"]
for frame, x in ((1, -0.8), (2, 0.0), (3, 0.8), (4, 0.8)):
    cube.location.x = x
    cube.keyframe_insert("location", frame=frame)
# Frame 4: the cube's mesh itself changes (a shape key from 0 to 1), the plane's does not.
cube.shape_key_add(name="Basis")
key = cube.shape_key_add(name="Tall")
for point in key.data:
    point.co.z *= 1.5
key.value = 0.0
key.keyframe_insert("value", frame=3)
key.value = 1.0
key.keyframe_insert("value", frame=4)
scene.frame_start, scene.frame_end = 1, 4


def render_animation(name, persistent):
    """The child `blender -a` of the scene saved with Persistent Data on or off: its frames' path
    pattern and per frame (update kind, meshes exported) from its log lines."""
    scene.render.use_persistent_data = persistent
    blend = support.temporary_path(f"{name}.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend, copy=True)
    output = support.temporary_path(f"{name}_")
    command = [bpy.app.binary_path, "-b", "--factory-startup", "--python-use-system-env", "--addons", "celray_toon",
               blend, "-E", "CELRAY", "-o", output + "####", "-F", "OPEN_EXR", "-a"]
    run = subprocess.run(command, capture_output=True, text=True, timeout=280)
    log = run.stdout + run.stderr
    support.check(run.returncode == 0, f"blender -a exited {run.returncode}:\n{log}")
    found = re.findall(r"^celray: \d+ objects, \d+ triangles \((\w+), (\d+) meshes exported\)", run.stdout, re.M)
    kinds, exported = [k for k, _ in found], [int(n) for _, n in found]
    # Fingerprints without Persistent Data (a new depsgraph each frame), the depsgraph's own
    # updates with it: the same answer.
    support.check(kinds == ["built", "refit", "refit", "rebuilt"], f"{name}: frames' updates {kinds}:\n{log}")
    support.check(exported == [2, 0, 0, 1], f"{name}: meshes exported per frame {exported}:\n{log}")
    return output


outputs = [render_animation("fingerprints", False), render_animation("persistent", True)]
scene.render.use_persistent_data = False

scene.render.image_settings.file_format = 'OPEN_EXR'
for frame in (1, 2, 3, 4):
    scene.frame_set(frame)
    alone = support.render_image(scene, f"alone{frame}.exr")
    support.check(support.engine_stats()["update"] == "built", f"frame {frame} alone did not build afresh")
    for output in outputs:
        animated = support.read_image(f"{output}{frame:04d}.exr")
        support.check(animated.shape == alone.shape, f"frame {frame}: shapes {animated.shape} and {alone.shape}")
        different = np.count_nonzero(np.any(animated != alone, axis=-1))
        support.check(different == 0, f"frame {frame} of {output}: {different} pixels differ from the frame alone")
print("blender -a, with and without Persistent Data: built, refit, refit, rebuilt (one mesh); "
      "every frame equals its single-frame render")
