"""`blender -b file.blend -E CELRAY -f 1` renders a saved file with the add-on: the file is saved
with Blender's own engine, so the frame is celray's only through -E, and the PNG it writes shows
the cube where the in-process render does."""

import os
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
scene = bpy.context.scene
scene.render.resolution_percentage = 20  # 384 x 216
scene.render.film_transparent = True
scene.render.engine = 'BLENDER_EEVEE'
blend = support.temporary_path("cube.blend")
bpy.ops.wm.save_as_mainfile(filepath=blend)

output = support.temporary_path("frame_")
command = [bpy.app.binary_path, "-b", "--factory-startup", "--python-use-system-env",
           "--addons", "celray_toon", blend, "-E", "CELRAY", "-o", output, "-F", "PNG", "-f", "1"]
run = subprocess.run(command, capture_output=True, text=True, timeout=280)
log = run.stdout + run.stderr
support.check(run.returncode == 0, f"blender exited {run.returncode}:\n{log}")
support.check("celray: 1 objects, 12 triangles" in log, f"no celray render line in the output:\n{log}")
frame = output + "0001.png"
support.check(os.path.exists(frame), f"{frame} not written:\n{log}")

from_command_line = support.read_image(frame)
scene.render.engine = 'CELRAY'
in_process = support.render_image(scene)
support.check(from_command_line.shape == in_process.shape,
              f"shapes {from_command_line.shape} and {in_process.shape}")
# The PNG's alpha is 8-bit coverage; the covered regions agree.
mismatch = np.count_nonzero(support.covered(from_command_line) != support.covered(in_process))
support.check(mismatch == 0, f"{mismatch} pixels covered in one render and not the other")
support.check(support.covered(in_process).sum() > 1000, "the cube is missing")
print(f"command line: {frame} matches the in-process render")
