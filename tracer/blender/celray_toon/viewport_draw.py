"""The engine's view_update and view_draw: Blender's side of the live viewport (viewport.py).

view_update syncs the viewport's kept scene with the depsgraph; view_draw asks for the view the
region shows and draws the newest finished frame as a GPU texture through Blender's display
transform (bind_display_space_shader, as Cycles' add-on draws), a coarse frame scaled up to the
region. While a pass is under way a timer on Blender's thread polls for its frame and tags the
redraw, so the UI is never blocked by a render.
"""

import sys

import bpy
import numpy as np

from . import camera_export, material_export, viewport

POLL_SECONDS = 1.0 / 60.0


def region_view(context):
    """(width, height, view, projection) of the 3D view being drawn: its own matrices, so a free
    view, a camera view (zoomed and panned) and an orthographic view all render as they show."""
    region, space = context.region, context.region_data
    return (int(region.width), int(region.height), np.array(space.view_matrix, dtype=np.float64),
            np.array(space.window_matrix, dtype=np.float64))


def session_of(engine, celray):
    session = getattr(engine, "_viewport", None)
    if session is None or session.celray is not celray:
        textures = material_export.TextureWriter(engine._texture_folder(), celray.write_image,
                                                 bpy.context.scene.celray.color_output == 'RAW')
        session = engine._viewport = viewport.ViewportSession(celray, textures)
    return session


def _report(engine, message):
    engine.report({'ERROR'}, f"celray: {message}")
    if bpy.app.background:
        print(f"celray: error: {message}", file=sys.stderr)


def sync(engine, depsgraph, settings, width, height, view, projection):
    """The depsgraph into the engine's viewport session; its update kind, or None after an error."""
    from .engine import import_celray
    try:
        celray = import_celray()
    except ImportError as error:
        _report(engine, f"the celray Python module cannot be imported ({error})")
        return None
    session = session_of(engine, celray)
    session.threads = settings.threads
    try:
        return session.sync(depsgraph, settings, width, height, view, projection)
    except (celray.Error, ValueError, TypeError, camera_export.CameraExportError) as error:
        engine._viewport = None
        session.stop()
        _report(engine, str(error))
        return None


def view_update(engine, context, depsgraph):
    width, height, view, projection = region_view(context)
    sync(engine, depsgraph, depsgraph.scene.celray, width, height, view, projection)
    engine.tag_redraw()


def display_pixels(frame, color_output):
    """A frame's pixels as the texture wants them: bottom-up, scene linear, flat float32."""
    from .engine import srgb_to_linear
    pixels = np.array(frame.image[::-1], dtype=np.float32, order='C')
    if color_output == 'DISPLAY':
        pixels[..., :3] = srgb_to_linear(np.clip(pixels[..., :3], 0.0, 1.0))
    return pixels.ravel()


class _Drawn:
    """The texture of the frame drawn last (made again only when the frame changes)."""
    __slots__ = ("frame", "texture")

    def __init__(self, frame, texture):
        self.frame, self.texture = frame, texture


def _texture(frame, color_output):
    import gpu
    height, width = frame.image.shape[:2]
    data = gpu.types.Buffer('FLOAT', width * height * 4, display_pixels(frame, color_output))
    return gpu.types.GPUTexture((width, height), format='RGBA16F', data=data)


def _poll_for_frame(engine, session):
    """A timer on Blender's thread: tags a redraw once a newer frame than the drawn one is done."""
    def poll():
        try:
            drawn = getattr(engine, "_drawn", None)
            frame = session.newest_frame()
            if frame is not None and (drawn is None or drawn.frame is not frame):
                engine.tag_redraw()  # view_draw draws it and polls again while passes remain
            elif getattr(engine, "_viewport", None) is session and session.busy():
                return POLL_SECONDS
            engine._polling = False
        except ReferenceError:  # the engine was freed (viewport closed)
            pass
        return None
    if not getattr(engine, "_polling", False):
        engine._polling = True
        bpy.app.timers.register(poll, first_interval=POLL_SECONDS)


def view_draw(engine, context, depsgraph):
    import gpu
    from gpu_extras.presets import draw_texture_2d
    session = getattr(engine, "_viewport", None)
    if session is None:
        return
    width, height, view, projection = region_view(context)
    session.ask(width, height, view, projection)
    frame = session.newest_frame()
    if frame is None or frame.request is not session.request or frame.coarse:
        _poll_for_frame(engine, session)
    if frame is None:
        return
    drawn = getattr(engine, "_drawn", None)
    settings = depsgraph.scene.celray
    if drawn is None or drawn.frame is not frame:
        drawn = engine._drawn = _Drawn(frame, _texture(frame, settings.color_output))
    gpu.state.blend_set('ALPHA_PREMULT')
    engine.bind_display_space_shader(depsgraph.scene)
    # A coarse frame (or the last view's while the new one renders) fills the region, scaled.
    draw_texture_2d(drawn.texture, (0, 0), width, height)
    engine.unbind_display_space_shader()
    gpu.state.blend_set('NONE')
