"""The CELRAY render engine: export the evaluated depsgraph, render it with celray, fill the result.

F12 and every frame of an animation go through one kept scene per render job (kept_scene.py), so a
`blender -a` refits where only matrices changed; the live viewport (view_update, view_draw) is in
viewport_draw.py and viewport.py."""

import importlib
import os
import shutil
import sys
import tempfile
import time
import warnings

import bpy
import numpy as np

from . import camera_export, kept_scene, material_export, view_layer_passes, viewport_draw

# What the last render exported and how long each part took (read by scripts and the tests).
last_render_stats = {}


def import_celray():
    """The celray module: from the add-on's module folder preference, else Python's own search
    path, else the folders the build wrote into the add-on (its install and build folders)."""
    preferences = bpy.context.preferences.addons.get(__package__)
    folder = preferences.preferences.module_path if preferences is not None else ""
    if folder:
        folder = bpy.path.abspath(folder)
        if folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        return importlib.import_module("celray")
    except ImportError:
        try:
            from .module_locations import MODULE_FOLDERS
        except ImportError:  # the add-on run from the source folder
            raise
        for candidate in MODULE_FOLDERS:
            if os.path.isdir(candidate) and candidate not in sys.path:
                sys.path.append(candidate)
        return importlib.import_module("celray")


def srgb_to_linear(values):
    """The sRGB transfer function inverted, so that Blender's sRGB display gives the values back."""
    return np.where(values <= 0.04045, values / 12.92, ((values + 0.055) / 1.055) ** 2.4).astype(np.float32)


def result_pixels(image, transparent, color_output):
    """celray's top-down (H, W, 4) image as Blender's bottom-up (H * W, 4) Combined pass."""
    pixels = np.array(image[::-1], dtype=np.float32, order='C')
    if color_output == 'DISPLAY':
        pixels[..., :3] = srgb_to_linear(np.clip(pixels[..., :3], 0.0, 1.0))
    if not transparent:
        pixels[..., 3] = 1.0  # the background is in the colour already
    return pixels.reshape(-1, 4)


# The kept scene of each scene's render job (by scene name) and the job's texture folder.
_job_scenes = {}
_job_textures = []


def _job_folder():
    if not _job_textures:
        _job_textures.append(tempfile.mkdtemp(prefix="celray-textures-"))
    return _job_textures[0]


@bpy.app.handlers.persistent
def _end_job(*_arguments):
    """render_init, render_complete, render_cancel: a job's kept scenes and textures go."""
    _job_scenes.clear()
    while _job_textures:
        shutil.rmtree(_job_textures.pop(), ignore_errors=True)


_JOB_HANDLERS = ("render_init", "render_complete", "render_cancel")


class CelrayRenderEngine(bpy.types.RenderEngine):
    bl_idname = 'CELRAY'
    bl_label = "celray (toon)"
    bl_use_preview = False
    bl_use_postprocess = True

    def _fail(self, message):
        self.report({'ERROR'}, f"celray: {message}")
        if bpy.app.background:
            print(f"celray: error: {message}", file=sys.stderr)

    def render(self, depsgraph):
        started = time.perf_counter()
        try:
            celray = import_celray()
        except ImportError as error:
            self._fail(f"the celray Python module cannot be imported ({error}); set its folder in the "
                       "add-on's preferences or install it with the project")
            return
        settings = depsgraph.scene.celray
        # Blender makes an engine per frame (unless Persistent Data is on), so the kept scene of
        # one render job (every frame of a `blender -a`) lives here, from render_init to
        # render_complete: frame to frame it refits where only matrices changed.
        linear = settings.color_output == 'RAW'
        kept = _job_scenes.get(depsgraph.scene.name)
        if kept is None or kept.celray is not celray or kept.textures.linear != linear:
            kept = _job_scenes[depsgraph.scene.name] = kept_scene.KeptScene(celray, material_export.TextureWriter(
                _job_folder(), celray.write_image, linear))
        if not self._render(celray, depsgraph, settings, started, kept):
            _job_scenes.pop(depsgraph.scene.name, None)  # half-synced or cancelled: the next frame starts afresh

    def _texture_folder(self):
        """The textures Blender holds in memory, written once for the viewport's renders."""
        folder = getattr(self, "_folder", None)
        if folder is None:
            folder = self._folder = tempfile.mkdtemp(prefix="celray-textures-")
        return folder

    def __del__(self):
        folder = getattr(self, "_folder", None)
        if folder is not None:
            shutil.rmtree(folder, ignore_errors=True)
        session = getattr(self, "_viewport", None)
        if session is not None:
            session.stop()

    # -- the live viewport (viewport.py, viewport_draw.py) ---------------------------------------
    def view_update(self, context, depsgraph):
        viewport_draw.view_update(self, context, depsgraph)

    def view_draw(self, context, depsgraph):
        viewport_draw.view_draw(self, context, depsgraph)

    def update_render_passes(self, scene=None, renderlayer=None):
        view_layer_passes.register_passes(self, scene, renderlayer)

    def _render(self, celray, depsgraph, settings, started, kept):
        self.update_stats("", "celray: exporting")
        try:
            view, projection = kept_scene.camera_view(depsgraph, self.resolution_x, self.resolution_y)
        except camera_export.CameraExportError as error:
            self._fail(str(error))
            return
        if self.test_break():
            return
        try:
            # celray.Warning: repairs such as dropped zero-area triangles, passed on to Blender.
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always", celray.Warning)
                update = kept.sync(depsgraph, settings, self.resolution_x, self.resolution_y, view, projection,
                                   persistent=depsgraph.scene.render.use_persistent_data)
        except (celray.Error, ValueError, TypeError) as error:
            self._fail(str(error))
            return False
        description, scene = kept.description, kept.scene
        for warning in caught:
            description.warnings.append(str(warning.message))
        for warning in description.warnings:
            self.report({'WARNING'}, f"celray: {warning}")
            if bpy.app.background:
                print(f"celray: warning: {warning}", file=sys.stderr)
        exported = time.perf_counter()
        self.update_stats("", f"celray: rendering {description.triangle_count:,} triangles")
        view_layer = depsgraph.view_layer
        passes = view_layer_passes.enabled_passes(view_layer) if settings.backend == 'trace' else []
        header = {}
        try:
            if passes:
                channels = celray.render_passes(scene, traced=kept.traced, threads=settings.threads,
                                                progress=self.update_progress,
                                                cancel=self.test_break, aovs=view_layer_passes.wanted_aovs(passes),
                                                header=header)
                image = np.stack([channels[c] for c in "RGBA"], axis=-1)
            else:
                traced = {"traced": kept.traced} if settings.backend == 'trace' else {}
                image = celray.render(scene, backend=settings.backend, threads=settings.threads,
                                      progress=self.update_progress, cancel=self.test_break, **traced)
        except celray.Error as error:
            if not self.test_break():
                self._fail(str(error))
            return
        rendered = time.perf_counter()

        result = self.begin_result(0, 0, self.resolution_x, self.resolution_y, layer=view_layer.name)
        layer = result.layers[0]
        # foreach_set takes the (H * W, 4) array whole: about ten times faster than assigning rect.
        layer.passes["Combined"].rect.foreach_set(
            result_pixels(image, description.transparent, settings.color_output))
        context = {"view": description.view, "object_pass_index": description.object_pass_index,
                   "material_pass_index": description.material_pass_index}
        for p in passes:
            target = layer.passes.find_by_name(p.name, "")
            if target is None:
                continue
            values = view_layer_passes.pass_values(p, channels, context)
            target.rect.foreach_set(np.ascontiguousarray(values[::-1], dtype=np.float32).reshape(-1, p.channels))
        self.end_result(result)
        # The manifests go on the engine's whole render result, as Cycles puts them (a tile's result
        # keeps no metadata): the EXR's header and the compositor's Cryptomatte node read them there.
        whole = self.get_result()
        for field, value in view_layer_passes.cryptomatte_metadata(header, view_layer.name).items():
            whole.stamp_data_add_field(field, value)
        finished = time.perf_counter()

        last_render_stats.clear()
        last_render_stats.update(
            objects=len(description.objects), triangles=description.triangle_count,
            celray_triangles=sum(o.triangle_count for o in scene.objects),
            width=self.resolution_x, height=self.resolution_y,
            export_seconds=exported - started, render_seconds=rendered - exported,
            result_seconds=finished - rendered, warnings=list(description.warnings),
            passes=[p.name for p in passes], metadata=view_layer_passes.cryptomatte_metadata(header, view_layer.name),
            lights=list(description.lights), update=update, exported_meshes=kept.exported_meshes,
            sync_seconds=dict(kept.seconds))
        line = (f"celray: {len(description.objects)} objects, {description.triangle_count} triangles "
                f"({update}, {kept.exported_meshes} meshes exported); "
                f"export {exported - started:.3f} s (Blender {kept.seconds['export']:.3f}, "
                f"CPU {kept.seconds['export_cpu']:.3f}, scene "
                f"{kept.seconds['scene']:.3f}, BVH {kept.seconds['bvh']:.3f}), render {rendered - exported:.3f} s, "
                f"result {finished - rendered:.3f} s")
        self.update_stats("", line)
        if bpy.app.background:
            print(line)
        return True


def register():
    bpy.utils.register_class(CelrayRenderEngine)
    for name in _JOB_HANDLERS:
        getattr(bpy.app.handlers, name).append(_end_job)


def unregister():
    for name in _JOB_HANDLERS:
        handlers = getattr(bpy.app.handlers, name)
        if _end_job in handlers:
            handlers.remove(_end_job)
    _end_job()
    bpy.utils.unregister_class(CelrayRenderEngine)
