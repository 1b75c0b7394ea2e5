"""celray's settings stored in .blend files: the scene's render settings and each material's toon
uniforms (the seed's names: ambient, diffuse, specular, emission, shininess, opacity). The toon
look's properties come from the celray module's parameter declaration at registration."""

import warnings

import bpy
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty,
                       IntProperty, PointerProperty, StringProperty)

LINE_KINDS = ("outline", "crease", "depth", "material")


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
    lines: BoolProperty(name="Feature lines", default=False,
                        description="Draw outlines, creases, depth and material lines at a constant width")
    line_width: FloatProperty(name="Width", default=2.0, min=0.25, max=64.0, description="Line width in pixels")
    line_color: FloatVectorProperty(name="Colour", subtype='COLOR', size=3, min=0.0, max=1.0,
                                    default=(0.0, 0.0, 0.0))
    line_kinds: EnumProperty(
        name="Kinds", options={'ENUM_FLAG'}, default=set(LINE_KINDS),
        items=[('outline', "Outline", "an object against the background or another object"),
               ('crease', "Crease", "faces meeting at more than the crease angle"),
               ('depth', "Depth", "an object in front of itself"),
               ('material', "Material", "two materials of one mesh meet")])
    crease_angle: FloatProperty(name="Crease angle", default=30.0, min=0.0, max=180.0,
                                description="Degrees between face normals that make a crease")


class CelrayMaterialSettings(bpy.types.PropertyGroup):
    use_viewport_color: BoolProperty(
        name="From viewport colour", default=True,
        description="Diffuse from the material's viewport display colour, ambient a fraction of it, "
                    "opacity from its alpha")
    ambient_factor: FloatProperty(name="Ambient factor", default=0.125, min=0.0, max=1.0,
                                  description="Ambient colour as a fraction of the viewport colour")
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


def material_uniforms(material):
    """The seed's uniforms of a Blender material (None: Blender's default grey surface)."""
    if material is None:
        viewport, settings = (0.8, 0.8, 0.8, 1.0), None
    else:
        viewport, settings = tuple(material.diffuse_color), material.celray
    if settings is None or settings.use_viewport_color:
        factor = 0.125 if settings is None else settings.ambient_factor
        diffuse = tuple(viewport[:3])
        ambient = tuple(factor * c for c in diffuse)
        opacity = float(viewport[3])
    else:
        diffuse, ambient, opacity = tuple(settings.diffuse), tuple(settings.ambient), settings.opacity
    specular = (1.0, 1.0, 1.0) if settings is None else tuple(settings.specular)
    emission = (0.0, 0.0, 0.0) if settings is None else tuple(settings.emission)
    shininess = 2.5 if settings is None else settings.shininess
    return {"diffuse": diffuse, "ambient": ambient, "specular": specular, "emission": emission,
            "shininess": float(shininess), "opacity": float(opacity)}


classes = (CelrayPreferences, CelraySceneSettings, CelrayMaterialSettings)

# The toon properties registered from celray.schema() (toon_schema.ToonProperty), for the panel
# and the export; empty when the module could not be imported at registration.
TOON_PROPERTIES = []


def _add_toon_properties():
    from . import engine, toon_schema
    try:
        schema = engine.import_celray().schema()
    except (ImportError, AttributeError) as error:
        warnings.warn(f"celray: the toon settings need the celray module ({error}); only the preset's look is available")
        return
    TOON_PROPERTIES[:] = toon_schema.toon_properties(schema)
    for name, definition in toon_schema.annotations(TOON_PROPERTIES).items():
        CelraySceneSettings.__annotations__[name] = definition


def register():
    bpy.utils.register_class(CelrayPreferences)
    _add_toon_properties()
    for cls in classes[1:]:
        bpy.utils.register_class(cls)
    bpy.types.Scene.celray = PointerProperty(type=CelraySceneSettings)
    bpy.types.Material.celray = PointerProperty(type=CelrayMaterialSettings)


def unregister():
    del bpy.types.Material.celray
    del bpy.types.Scene.celray
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    for p in TOON_PROPERTIES:
        CelraySceneSettings.__annotations__.pop(p.attribute, None)
    TOON_PROPERTIES.clear()
