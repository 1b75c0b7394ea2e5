"""Panels: celray's scene settings in Render Properties, its toon uniforms on each material, and
Blender's own panels (output size, camera, lights, material slots) shown while CELRAY is the engine."""

import bpy

from . import object_settings, properties, scene_settings, toon_schema

ENGINE = 'CELRAY'
# Blender's panels that only make sense for its own engines' shading systems stay hidden.
SKIPPED_PANELS = {
    'VIEWLAYER_PT_filter', 'VIEWLAYER_PT_layer_passes', 'RENDER_PT_freestyle',
    'RENDER_PT_simplify', 'DATA_PT_light_probe', 'MATERIAL_PT_viewport', 'EEVEE_MATERIAL_PT_surface',
    'EEVEE_MATERIAL_PT_volume', 'EEVEE_MATERIAL_PT_settings',
}


class CelrayPanel:
    bl_space_type = 'PROPERTIES'
    bl_region_type = 'WINDOW'
    COMPAT_ENGINES = {ENGINE}

    @classmethod
    def poll(cls, context):
        return context.engine == ENGINE


class RENDER_PT_celray(CelrayPanel, bpy.types.Panel):
    bl_label = "celray"
    bl_context = "render"

    def draw(self, context):
        settings = context.scene.celray
        layout = self.layout
        layout.use_property_split = True
        layout.prop(settings, "backend")
        # The toon rows, made from celray.schema() at registration (toon_schema.py): the preset and
        # the always-sent keys, then each group's toggle and, when on, its keys.
        toon = properties.TOON_PROPERTIES
        for p in toon:
            if p.group is None:
                layout.prop(settings, p.attribute)
        for _, toggle, _ in toon_schema.GROUPS:
            if hasattr(settings, toggle):
                layout.prop(settings, toggle)
                if getattr(settings, toggle):
                    for p in toon:
                        if p.group == toggle:
                            layout.prop(settings, p.attribute)
        column = layout.column()
        column.active = settings.backend == 'trace'
        column.prop(settings, "shadows")
        column.prop(settings, "samples")
        if scene_settings.IMAGE_PROPERTIES:
            column.prop(settings, "use_filter")
            sub = column.column()
            sub.active = settings.use_filter
            for p in scene_settings.IMAGE_PROPERTIES:
                sub.prop(settings, p.attribute)
        layout.prop(settings, "threads")
        layout.prop(settings, "export_uvs")
        layout.prop(settings, "color_output")


class RENDER_PT_celray_lines(CelrayPanel, bpy.types.Panel):
    bl_label = "Feature lines"
    bl_context = "render"
    bl_parent_id = "RENDER_PT_celray"

    def draw_header(self, context):
        self.layout.prop(context.scene.celray, "lines", text="")

    def draw(self, context):
        settings = context.scene.celray
        layout = self.layout
        layout.use_property_split = True
        layout.active = settings.lines and settings.backend == 'trace'
        # Every lines.* key of celray.schema() (scene_settings.py).
        for p in scene_settings.LINE_PROPERTIES:
            if p.key == "lines.kinds":
                layout.column().prop(settings, p.attribute)
            else:
                layout.prop(settings, p.attribute)


class MATERIAL_PT_celray(CelrayPanel, bpy.types.Panel):
    bl_label = "celray"
    bl_context = "material"

    @classmethod
    def poll(cls, context):
        return context.engine == ENGINE and context.material is not None

    def draw(self, context):
        material = context.material
        settings = material.celray
        layout = self.layout
        layout.use_property_split = True
        layout.prop(settings, "source")
        if settings.source == 'VIEWPORT':
            layout.prop(material, "diffuse_color", text="Viewport colour")
        if settings.source != 'PANEL':
            layout.prop(settings, "ambient_factor")
        else:
            layout.prop(settings, "diffuse")
            layout.prop(settings, "ambient")
            layout.prop(settings, "opacity")
        layout.prop(settings, "specular")
        layout.prop(settings, "emission")
        layout.prop(settings, "shininess")
        object_settings.draw_overrides(layout, settings, object_settings.MATERIAL_OVERRIDES)


class OBJECT_PT_celray(CelrayPanel, bpy.types.Panel):
    bl_label = "celray"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return context.engine == ENGINE and context.object is not None and context.object.type != 'LIGHT'

    def draw(self, context):
        settings = context.object.celray
        layout = self.layout
        layout.use_property_split = True
        layout.prop(settings, "lines_mode")
        if settings.lines_mode == 'OWN':
            for p in object_settings.OBJECT_LINE_PROPERTIES:
                layout.prop(settings, p.attribute)
        object_settings.draw_overrides(layout, settings, object_settings.OBJECT_OVERRIDES)


class DATA_PT_celray_light(CelrayPanel, bpy.types.Panel):
    bl_label = "celray"
    bl_context = "data"

    @classmethod
    def poll(cls, context):
        return context.engine == ENGINE and context.light is not None

    def draw(self, context):
        light = context.light
        layout = self.layout
        layout.use_property_split = True
        # Blender's own Light panel shows only the type under an engine of its own: colour and
        # energy are here (celray's intensity from them: README, Lights); Spot/Area Shape are Blender's.
        layout.prop(light, "color")
        layout.prop(light, "energy", text="Strength" if light.type == 'SUN' else "Power")
        if light.type == 'AREA':
            layout.prop(light, "spread")
        layout.prop(light.celray, "key")
        layout.prop(light, "use_shadow", text="Shadows")


class VIEWLAYER_PT_celray_passes(CelrayPanel, bpy.types.Panel):
    bl_label = "Passes"
    bl_context = "view_layer"

    def draw(self, context):
        view_layer = context.view_layer
        layout = self.layout
        layout.use_property_split = True
        column = layout.column(heading="Data")
        for toggle in ("use_pass_combined", "use_pass_z", "use_pass_normal", "use_pass_object_index",
                       "use_pass_material_index", "use_pass_shadow"):
            column.prop(view_layer, toggle)
        column = layout.column(heading="Toon")
        own = view_layer.celray
        for toggle in ("use_pass_line", "use_pass_band", "use_pass_intensity"):
            column.prop(own, toggle)
        layout.column().prop(own, "line_kinds")
        column = layout.column(heading="Cryptomatte")
        column.prop(view_layer, "use_pass_cryptomatte_object", text="Object")
        column.prop(view_layer, "use_pass_cryptomatte_material", text="Material")
        column.prop(view_layer, "pass_cryptomatte_depth", text="Levels")


classes = (RENDER_PT_celray, RENDER_PT_celray_lines, MATERIAL_PT_celray, OBJECT_PT_celray, DATA_PT_celray_light,
           VIEWLAYER_PT_celray_passes)


def _builtin_panels():
    """Blender's panels that declare support for its own Workbench engine (the engine-neutral ones)."""
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if engines is not None and 'BLENDER_RENDER' in engines and panel.__name__ not in SKIPPED_PANELS:
            yield panel


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    for panel in _builtin_panels():
        panel.COMPAT_ENGINES.add(ENGINE)
    # The material slot list, so materials can be picked and added under this engine.
    for name in ('EEVEE_MATERIAL_PT_context_material',):
        panel = getattr(bpy.types, name, None)
        if panel is not None:
            panel.COMPAT_ENGINES.add(ENGINE)


def unregister():
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if engines is not None:
            engines.discard(ENGINE)
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
