"""celray (toon): Blender render engine add-on that renders the evaluated scene with celray's
toon ray tracer through the celray Python module."""

bl_info = {
    "name": "celray (toon)",
    "author": "celray",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > celray (toon)",
    "description": "Toon (cel) stills ray traced by celray: bands, outlines, feature lines, shadows",
    "category": "Render",
}

if "bpy" in locals():
    import importlib
    for _module in (toon_schema, scene_settings, object_settings, view_layer_passes, properties, camera_export,
                    material_export, light_export, mesh_export, scene_export, kept_scene, viewport, viewport_draw,
                    engine, ui):  # noqa: F821
        importlib.reload(_module)
else:
    from . import (toon_schema, scene_settings, object_settings, view_layer_passes, properties, camera_export,
                   material_export, light_export, mesh_export, scene_export, kept_scene, viewport, viewport_draw,
                   engine, ui)

import bpy  # noqa: E402  (after the reload test above, which looks for it)


def register():
    properties.register()
    engine.register()
    ui.register()


def unregister():
    ui.unregister()
    engine.unregister()
    properties.unregister()
