"""Per-object and per-material celray settings, table-driven from celray.schema().

An object can draw the scene's feature lines (default), none, or its own style: every `lines.*`
key of the schema is a property of its own there (the scene format's per-object "lines" block).
Keys the schema declares per object (`objects[].<key>`) or per material (`materials[].<key>`,
`material.<key>`) become a row with an override toggle in Object or Material Properties, and
reach celray as add_object / Material keywords (snake_case) once the module takes them; until
then a render says, once, that they are not applied."""

import bpy
from bpy.props import BoolProperty, EnumProperty

from . import scene_settings, toon_schema

OBJECT_PREFIXES = ("objects[].",)
MATERIAL_PREFIXES = ("materials[].", "material.")


class OverrideProperty:
    """A per-object or per-material schema key: its value property and its toggle."""
    __slots__ = ("key", "path", "attribute", "toggle", "definition")

    def __init__(self, key, path, attribute, definition):
        self.key, self.path, self.definition = key, path, definition
        self.attribute, self.toggle = attribute, "use_" + attribute


def override_properties(schema, prefixes):
    found = []
    for entry in schema:
        prefix = next((p for p in prefixes if entry["key"].startswith(p)), None)
        if prefix is None or entry.get("custom"):
            continue
        path = entry["key"][len(prefix):]
        definition = toon_schema.blender_property(entry)
        if definition is not None:
            attribute = "_".join(toon_schema.snake_case(part) for part in path.split("."))
            found.append(OverrideProperty(entry["key"], path, attribute, definition))
    return found


OBJECT_LINE_PROPERTIES = []
OBJECT_OVERRIDES = []
MATERIAL_OVERRIDES = []


class CelrayObjectSettings(bpy.types.PropertyGroup):
    lines_mode: EnumProperty(
        name="Feature lines", default='SCENE',
        items=[('SCENE', "Scene's", "the scene's feature lines"),
               ('NONE', "None", "this object draws none of its lines"),
               ('OWN', "Own style", "this object's own lines block")])


class CelrayLightSettings(bpy.types.PropertyGroup):
    key: BoolProperty(name="Key light", default=False,
                      description="This light drives the toon bands (default: the brightest light)")


def add_annotations(schema, object_settings, material_settings):
    """Fills the tables and adds their properties to the property groups (before registering)."""
    OBJECT_LINE_PROPERTIES[:] = scene_settings.line_properties(schema, prefix="line_")
    OBJECT_OVERRIDES[:] = override_properties(schema, OBJECT_PREFIXES)
    MATERIAL_OVERRIDES[:] = override_properties(schema, MATERIAL_PREFIXES)
    for p in OBJECT_LINE_PROPERTIES:
        object_settings.__annotations__[p.attribute] = p.definition
    for table, cls in ((OBJECT_OVERRIDES, object_settings), (MATERIAL_OVERRIDES, material_settings)):
        for p in table:
            cls.__annotations__[p.attribute] = p.definition
            cls.__annotations__[p.toggle] = BoolProperty(name=f"Override {p.path}", default=False,
                                                         description="Set this instead of the scene's")


def object_lines(obj):
    """An object's lines: None (the scene's), False (none) or LineStyle keywords (its own)."""
    settings = getattr(obj, "celray", None)
    if settings is None or settings.lines_mode == 'SCENE':
        return None
    if settings.lines_mode == 'NONE':
        return False
    return scene_settings.line_keywords(settings, OBJECT_LINE_PROPERTIES)


def overrides(owner, table):
    """The overridden keys of an object or material as nested keyword dicts (snake_case)."""
    settings = getattr(owner, "celray", None)
    result = {}
    for p in table:
        if settings is None or not getattr(settings, p.toggle):
            continue
        value = getattr(settings, p.attribute)
        if hasattr(value, "__len__") and not isinstance(value, str):
            value = tuple(float(v) for v in value)
        parts = [toon_schema.snake_case(part) for part in p.path.split(".")]
        target = result
        for part in parts[:-1]:
            target = target.setdefault(part, {})
        target[parts[-1]] = value
    return result


def draw_overrides(layout, settings, table):
    for p in table:
        row = layout.row(heading=p.path)
        row.prop(settings, p.toggle, text="")
        sub = row.row()
        sub.active = getattr(settings, p.toggle)
        sub.prop(settings, p.attribute, text=p.path)


classes = (CelrayObjectSettings, CelrayLightSettings)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.celray = bpy.props.PointerProperty(type=CelrayObjectSettings)
    bpy.types.Light.celray = bpy.props.PointerProperty(type=CelrayLightSettings)


def unregister():
    del bpy.types.Light.celray
    del bpy.types.Object.celray
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    for p in OBJECT_LINE_PROPERTIES:
        CelrayObjectSettings.__annotations__.pop(p.attribute, None)
    for p in OBJECT_OVERRIDES:
        CelrayObjectSettings.__annotations__.pop(p.attribute, None)
        CelrayObjectSettings.__annotations__.pop(p.toggle, None)
