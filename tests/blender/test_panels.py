"""The add-on's panels draw without an error and every row they show is a real property: each
panel's draw() runs against a layout that records its rows (a headless Blender has no window to
draw into), for the scene, a material, an object, a light and the view layer, with every toggle
that reveals more rows on."""

import os
import sys
import types

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402
from celray_toon import object_settings, ui  # noqa: E402


class RecordingLayout:
    def __init__(self, rows):
        self.rows = rows
        self.use_property_split = False
        self.active = True

    def prop(self, data, attribute, **_):
        support.check(attribute in data.bl_rna.properties, f"{type(data).__name__} has no property '{attribute}'")
        self.rows.append(attribute)

    def row(self, **_):
        return RecordingLayout(self.rows)

    column = row


class Context:
    def __init__(self, **values):
        self.__dict__.update(values)
        self.engine = 'CELRAY'


scene = bpy.context.scene
scene.render.engine = 'CELRAY'
settings = scene.celray
for name in ("use_custom_toon", "use_custom_model", "use_custom_highlight", "use_custom_rim", "use_filter"):
    if hasattr(settings, name):
        setattr(settings, name, True)
cube = bpy.data.objects["Cube"]
cube.celray.lines_mode = 'OWN'
material = bpy.data.materials["Material"]
light = bpy.data.objects["Light"]
context = Context(scene=scene, material=material, object=cube, light=light.data, view_layer=scene.view_layers[0])
drawn = {}
for cls in ui.classes:
    support.check(cls.poll(context), f"{cls.__name__} does not show under CELRAY")
    rows = []
    panel = types.SimpleNamespace(layout=RecordingLayout(rows))  # draw() reads only self.layout
    if hasattr(cls, "draw_header"):
        cls.draw_header(panel, context)
    cls.draw(panel, context)
    drawn[cls.__name__] = len(rows)
for source in ('NODES', 'VIEWPORT', 'PANEL'):
    material.celray.source = source
    rows = []
    panel = types.SimpleNamespace(layout=RecordingLayout(rows))
    ui.MATERIAL_PT_celray.draw(panel, context)
support.check(drawn["OBJECT_PT_celray"] > len(object_settings.OBJECT_LINE_PROPERTIES), f"object panel rows {drawn}")
support.check(drawn["RENDER_PT_celray_lines"] >= 7, f"lines panel rows {drawn}")
support.check(drawn["VIEWLAYER_PT_celray_passes"] >= 12, f"passes panel rows {drawn}")
support.check(drawn["DATA_PT_celray_light"] >= 4, f"the light panel lacks colour and energy: {drawn}")
print(f"panels: {drawn}")
