"""The CELRAY render engine: export the evaluated depsgraph, render it with celray, fill the result."""

import importlib
import os
import sys
import time
import warnings

import bpy
import numpy as np

from . import camera_export, scene_export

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
        self.update_stats("", "celray: exporting")
        try:
            description = scene_export.export_scene(depsgraph, self.resolution_x, self.resolution_y)
        except camera_export.CameraExportError as error:
            self._fail(str(error))
            return
        for warning in description.warnings:
            self.report({'WARNING'}, f"celray: {warning}")
        if self.test_break():
            return
        try:
            # celray.Warning: repairs such as dropped zero-area triangles, passed on to Blender.
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always", celray.Warning)
                scene = scene_export.build_celray_scene(celray, description, settings)
        except (celray.Error, ValueError, TypeError) as error:
            self._fail(str(error))
            return
        for warning in caught:
            description.warnings.append(str(warning.message))
            self.report({'WARNING'}, f"celray: {warning.message}")
        exported = time.perf_counter()
        self.update_stats("", f"celray: rendering {description.triangle_count:,} triangles")
        try:
            image = celray.render(scene, backend=settings.backend, threads=settings.threads,
                                  progress=self.update_progress, cancel=self.test_break)
        except celray.Error as error:
            if not self.test_break():
                self._fail(str(error))
            return
        rendered = time.perf_counter()

        result = self.begin_result(0, 0, self.resolution_x, self.resolution_y,
                                   layer=depsgraph.view_layer.name)
        # foreach_set takes the (H * W, 4) array whole: about ten times faster than assigning rect.
        result.layers[0].passes["Combined"].rect.foreach_set(
            result_pixels(image, description.transparent, settings.color_output))
        self.end_result(result)
        finished = time.perf_counter()

        last_render_stats.clear()
        last_render_stats.update(
            objects=len(description.objects), triangles=description.triangle_count,
            celray_triangles=sum(o.triangle_count for o in scene.objects),
            width=self.resolution_x, height=self.resolution_y,
            export_seconds=exported - started, render_seconds=rendered - exported,
            result_seconds=finished - rendered, warnings=list(description.warnings))
        line = (f"celray: {len(description.objects)} objects, {description.triangle_count} triangles; "
                f"export {exported - started:.3f} s, render {rendered - exported:.3f} s, "
                f"result {finished - rendered:.3f} s")
        self.update_stats("", line)
        if bpy.app.background:
            print(line)


def register():
    bpy.utils.register_class(CelrayRenderEngine)


def unregister():
    bpy.utils.unregister_class(CelrayRenderEngine)
