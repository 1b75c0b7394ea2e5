"""celray's settings stored in .blend files: the scene's render settings and each material's toon
uniforms (the seed's names: ambient, diffuse, specular, emission, shininess, opacity). The toon
look's, the lines' and the per-object properties come from the celray module's parameter
declaration at registration (toon_schema.py, scene_settings.py, object_settings.py)."""

import warnings

import bpy
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty,
                       IntProperty, PointerProperty, StringProperty)



class CelrayPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    module_path: StringProperty(
        name="celray module folder", subtype='DIR_PATH', default="",
        description="Folder holding the celray Python module, when Blender's Python does not "
                    "find it on its own (empty: the usual module search path)")

    def draw(self, context):
        self.layout.prop(self, "module_path")


class CelraySceneSettings(bpy.types.PropertyGroup):
    backend: EnumProperty(
        name="Back end", default='trace',
        items=[('trace', "Traced", "celray's Embree ray tracer"),
               ('raster', "Raster", "the seed's GLSL through OpenGL (no shadows, no lines)")])
    # The toon look's properties (preset, silhouette line, the seed's numbers, the general model,
    # its highlight and rim) are added by register() from celray.schema(): toon_schema.py.
    shadows: BoolProperty(name="Shadows", default=False,
                          description="Trace shadow rays: a point that cannot see the light is in the lowest band")
    samples: IntProperty(name="Samples", default=1, min=1, max=16,
                         description="Anti-aliasing: samples x samples rays per pixel")
    threads: IntProperty(name="Threads", default=0, min=0, max=1024,
                         description="Render threads (0: one per core); the image is the same for any value")
    export_uvs: BoolProperty(
        name="Texture coordinates", default=True,
        description="Export the active UV map (celray's textures read it; off saves the time on big meshes)")
    color_output: EnumProperty(
        name="Colour", default='RAW',
        items=[('RAW', "Scene linear",
                "celray's values go into the render result as they are; Blender's view transform applies"),
               ('DISPLAY', "As celray's PNG",
                "celray's values are taken as display (sRGB) values, so the Standard view transform "
                "shows exactly what celray's own PNG holds")])
    # The feature lines (`lines` and every lines.* key) and the filter come from celray.schema()
    # at registration too: scene_settings.py.


class CelrayMaterialSettings(bpy.types.PropertyGroup):
    source: EnumProperty(
        name="Colour from", default='NODES',
        items=[('NODES', "Shader nodes", "the Principled BSDF's Base Color (or its Image Texture), Emission and "
                "Alpha; the viewport colour where the nodes cannot be mapped (README: Materials)"),
               ('VIEWPORT', "Viewport colour", "the material's viewport display colour and alpha"),
               ('PANEL', "This panel", "the seed's uniforms as set below")])
    ambient_factor: FloatProperty(name="Ambient factor", default=0.125, min=0.0, max=1.0,
                                  description="Ambient colour as a fraction of the diffuse colour")
    diffuse: FloatVectorProperty(name="Diffuse", subtype='COLOR', size=3, min=0.0, soft_max=1.0,
                                 default=(0.8, 0.3, 0.2))
    ambient: FloatVectorProperty(name="Ambient", subtype='COLOR', size=3, min=0.0, soft_max=1.0,
                                 default=(0.1, 0.05, 0.05))
    specular: FloatVectorProperty(name="Specular", subtype='COLOR', size=3, min=0.0, soft_max=1.0,
                                  default=(1.0, 1.0, 1.0))
    emission: FloatVectorProperty(name="Emission", subtype='COLOR', size=3, min=0.0, soft_max=1.0,
                                  default=(0.0, 0.0, 0.0))
    shininess: FloatProperty(name="Shininess", default=2.5, min=0.0, soft_max=10.0,
                             description="The highlight band multiplies the colour by this")
    opacity: FloatProperty(name="Opacity", default=1.0, min=0.0, max=1.0)


classes = (CelrayPreferences, CelraySceneSettings, CelrayMaterialSettings)

# The toon properties registered from celray.schema() (toon_schema.ToonProperty), for the panel
# and the export; empty when the module could not be imported at registration.
TOON_PROPERTIES = []


def _add_toon_properties():
    from . import engine, object_settings, scene_settings, toon_schema
    try:
        schema = engine.import_celray().schema()
    except (ImportError, AttributeError) as error:
        warnings.warn(f"celray: the toon settings need the celray module ({error}); only the preset's look is available")
        return
    TOON_PROPERTIES[:] = toon_schema.toon_properties(schema)
    for name, definition in toon_schema.annotations(TOON_PROPERTIES).items():
        CelraySceneSettings.__annotations__[name] = definition
    for name, definition in scene_settings.annotations(schema).items():
        CelraySceneSettings.__annotations__[name] = definition
    object_settings.add_annotations(schema, object_settings.CelrayObjectSettings, CelrayMaterialSettings)


def register():
    bpy.utils.register_class(CelrayPreferences)
    _add_toon_properties()
    for cls in classes[1:]:
        bpy.utils.register_class(cls)
    bpy.types.Scene.celray = PointerProperty(type=CelraySceneSettings)
    bpy.types.Material.celray = PointerProperty(type=CelrayMaterialSettings)
    from . import object_settings, scene_settings, view_layer_passes
    object_settings.register()
    view_layer_passes.register(scene_settings.LINE_KINDS_FOUND or None)


def unregister():
    from . import object_settings, scene_settings, view_layer_passes
    view_layer_passes.unregister()
    object_settings.unregister()
    del bpy.types.Material.celray
    del bpy.types.Scene.celray
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    for p in TOON_PROPERTIES:
        CelraySceneSettings.__annotations__.pop(p.attribute, None)
    TOON_PROPERTIES.clear()
    for p in scene_settings.LINE_PROPERTIES + scene_settings.IMAGE_PROPERTIES:
        CelraySceneSettings.__annotations__.pop(p.attribute, None)
