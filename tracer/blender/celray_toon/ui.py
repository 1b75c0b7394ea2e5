"""Panels: celray's scene settings in Render Properties, its toon uniforms on each material, and
Blender's own panels (output size, camera, lights, material slots) shown while CELRAY is the engine."""

import bpy

from . import properties, toon_schema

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
        layout.prop(settings, "line_width")
        layout.prop(settings, "line_color")
        layout.prop(settings, "crease_angle")
        layout.column().prop(settings, "line_kinds")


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
        layout.prop(settings, "use_viewport_color")
        if settings.use_viewport_color:
            layout.prop(material, "diffuse_color", text="Viewport colour")
            layout.prop(settings, "ambient_factor")
        else:
            layout.prop(settings, "diffuse")
            layout.prop(settings, "ambient")
            layout.prop(settings, "opacity")
        layout.prop(settings, "specular")
        layout.prop(settings, "emission")
        layout.prop(settings, "shininess")


classes = (RENDER_PT_celray, RENDER_PT_celray_lines, MATERIAL_PT_celray)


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
