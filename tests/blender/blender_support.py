"""What the Blender tests share: render the current scene through the CELRAY engine exactly as F12
does (the render operator, the render result, an image file), read the image back, project points
with Blender's own camera code, and a temporary folder per test.

Each test runs inside `blender -b --factory-startup --addons celray_toon --python test_x.py`;
an uncaught exception fails it (CTest passes --python-exit-code 1).
"""

import atexit
import os
import shutil
import sys
import tempfile

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view

_temporary = tempfile.mkdtemp(prefix="celray-blender-test-")
atexit.register(shutil.rmtree, _temporary, ignore_errors=True)


def temporary_path(name):
    return os.path.join(_temporary, name)


def check(condition, message):
    """An assertion that also runs under python -O and says what failed."""
    if not condition:
        raise AssertionError(message)


def engine_stats():
    from celray_toon import engine
    return dict(engine.last_render_stats)


def render_image(scene=None, name="render.exr"):
    """Render with CELRAY through bpy.ops.render.render and return the Combined pass as float32
    (H, W, 4), rows top-down like celray's images. EXR keeps the values, untouched by the view
    transform."""
    scene = scene or bpy.context.scene
    check(scene.render.engine == 'CELRAY', f"engine is {scene.render.engine}, not CELRAY")
    from celray_toon import engine
    engine.last_render_stats.clear()
    path = temporary_path(name)
    settings = scene.render.image_settings
    settings.file_format = 'OPEN_EXR'
    settings.color_depth = '32'
    settings.exr_codec = 'ZIP'
    settings.color_mode = 'RGBA'
    scene.render.filepath = path
    scene.render.use_file_extension = False
    result = bpy.ops.render.render(write_still=True)
    check(result == {'FINISHED'}, f"render operator returned {result}")
    check(engine.last_render_stats, "the CELRAY engine did not render (an error was reported)")
    return read_image(path)


def read_image(path):
    image = bpy.data.images.load(path, check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    return pixels.reshape(height, width, 4)[::-1].copy()


def pixel_of(scene, camera, point):
    """The pixel (column, row from the top, as floats) where Blender's camera sees a world point."""
    projected = world_to_camera_view(scene, camera, point)
    scale = scene.render.resolution_percentage / 100.0
    width = int(scene.render.resolution_x * scale)
    height = int(scene.render.resolution_y * scale)
    return projected.x * width, (1.0 - projected.y) * height


def covered(image):
    """Pixels an object covers (the film is transparent: alpha is celray's coverage)."""
    return image[..., 3] > 0.5


def use_module_path():
    """The tests find the celray module through PYTHONPATH (Blender reads it with
    --python-use-system-env); say so plainly when it is missing."""
    try:
        import celray  # noqa: F401
    except ImportError as error:
        raise AssertionError(f"celray module not importable ({error}); sys.path = {sys.path}")
