"""The active camera as the view and projection matrices Blender itself renders with.

Blender's camera looks down its local -Z with +Y up, as OpenGL's does, so the view matrix is the
inverse of the camera's world matrix (scale removed, as Blender removes it). The projection comes
from Object.calc_matrix_camera, Blender's own function: sensor fit (AUTO, HORIZONTAL, VERTICAL),
shift, clip range, the render size and the pixel aspect are then exactly Blender's.
"""

import numpy as np


class CameraExportError(Exception):
    pass


def render_size(render):
    """The output size in pixels: resolution times percentage, as Blender rounds it."""
    scale = render.resolution_percentage / 100.0
    return max(1, int(render.resolution_x * scale)), max(1, int(render.resolution_y * scale))


def camera_matrices(depsgraph, camera_object, width, height):
    """(view, projection) as numpy 4x4 float64, column-vector convention (clip = P @ V @ world)."""
    if camera_object is None:
        raise CameraExportError("the scene has no active camera")
    if camera_object.type != 'CAMERA':
        raise CameraExportError(f"the active camera '{camera_object.name}' is not a camera object")
    data = camera_object.data
    # Blender's own projection for both: an orthographic one's ortho_scale and sensor fit included.
    if data.type not in ('PERSP', 'ORTHO'):
        raise CameraExportError(
            f"camera '{camera_object.name}': only perspective and orthographic cameras are supported (this one is {data.type})")
    render = depsgraph.scene.render
    projection = camera_object.calc_matrix_camera(
        depsgraph, x=width, y=height,
        scale_x=render.pixel_aspect_x, scale_y=render.pixel_aspect_y)
    view = camera_object.matrix_world.normalized().inverted()
    return np.array(view, dtype=np.float64), np.array(projection, dtype=np.float64)
