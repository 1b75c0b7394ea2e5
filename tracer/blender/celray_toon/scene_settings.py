"""The scene's feature lines and image settings as Blender properties made from celray.schema()
(every `lines.*` key, `image.samples`, `image.filter.*`), and their way back into a celray.Scene.

New keys the library declares for the lines block appear here without a line of their own: each
becomes a property `line_<key>` (snake_case), a panel row, and a celray.LineStyle keyword when
LineStyle takes it. The line kinds come from the schema entry's choices (else the kinds the
library has always had)."""

import re

from bpy.props import BoolProperty, EnumProperty

from . import toon_schema

FALLBACK_LINE_KINDS = ("outline", "crease", "depth", "material")
LINES_PREFIX = "lines."
# Image keys the add-on takes from the schema (the others come from Blender's own settings).
IMAGE_KEYS = {"image.filter.type": "filter_type", "image.filter.width": "filter_width"}


class SchemaProperty:
    """One schema key as a Blender property: its file key, property name and definition."""
    __slots__ = ("key", "attribute", "definition")

    def __init__(self, key, attribute, definition):
        self.key, self.attribute, self.definition = key, attribute, definition


def line_kinds(entry):
    """The kinds a lines block may name: the schema's choices, else the doc's list, else the four."""
    if entry.get("choices"):
        return list(entry["choices"])
    found = re.search(r"any of ([a-z, -]+)", entry.get("doc", ""))
    if found:
        return [k.strip() for k in found.group(1).split(",") if k.strip()]
    return list(FALLBACK_LINE_KINDS)


def kinds_property(kinds, default=None):
    return EnumProperty(name="Kinds", options={'ENUM_FLAG'}, default=set(kinds if default is None else default),
                        items=[(k, k.replace("-", " ").capitalize(), f"{k} lines") for k in kinds],
                        description="Which feature lines are drawn")


def line_properties(schema, prefix="line_"):
    """Every lines.* key but `enabled` (the panel header's toggle) as a property named prefix + key."""
    found = []
    for entry in schema:
        key = entry["key"]
        if not key.startswith(LINES_PREFIX) or key.count(".") != 1 or key == "lines.enabled":
            continue
        last = key.split(".", 1)[1]
        attribute = prefix + toon_schema.snake_case(last)
        if key == "lines.kinds":
            LINE_KINDS_FOUND[:] = line_kinds(entry)
            found.append(SchemaProperty(key, attribute, kinds_property(LINE_KINDS_FOUND)))
            continue
        definition = toon_schema.blender_property(entry)
        if definition is not None:
            found.append(SchemaProperty(key, attribute, definition))
    return found


def image_properties(schema):
    found = []
    for entry in schema:
        attribute = IMAGE_KEYS.get(entry["key"])
        if attribute is not None:
            definition = toon_schema.blender_property(entry)
            if definition is not None:
                found.append(SchemaProperty(entry["key"], attribute, definition))
    return found


LINE_PROPERTIES = []
IMAGE_PROPERTIES = []
LINE_KINDS_FOUND = []  # the kinds the schema's lines.kinds lists (the passes' "Line per kind" too)


def annotations(schema):
    """The scene settings' annotations for the lines and image keys (and fills the tables)."""
    LINE_PROPERTIES[:] = line_properties(schema)
    IMAGE_PROPERTIES[:] = image_properties(schema)
    result = {p.attribute: p.definition for p in LINE_PROPERTIES + IMAGE_PROPERTIES}
    lines_entry = next((e for e in schema if e["key"] == "lines.enabled"), None)
    result["use_filter"] = BoolProperty(
        name="Filter", default=False,
        description="Reconstruct the samples with this filter (off: each pixel's own samples, a box)")
    result["lines"] = BoolProperty(
        name="Feature lines", default=True,
        description=lines_entry["doc"] if lines_entry else "Draw the feature lines")
    return result


def accepted_keywords(function):
    """The keyword names a pybind11 function or constructor takes (from its signature line)."""
    signature = (function.__doc__ or "").split("\n", 1)[0]
    return set(re.findall(r"(\w+): ", signature)) - {"self"}


def _accepted_keywords(cls):
    return accepted_keywords(cls.__init__)


def supported(function, keywords, what, warnings):
    """The keywords `function` takes; the others are named in one warning."""
    accepted = accepted_keywords(function)
    unknown = sorted(set(keywords) - accepted)
    if unknown:
        message = f"this celray module takes no {what} {', '.join(unknown)} yet: not applied"
        if message not in warnings:
            warnings.append(message)
    return {k: v for k, v in keywords.items() if k in accepted}


def line_keywords(settings, properties, prefix="line_", use=None):
    """celray.LineStyle's keywords from the settings (`use(p)` False skips a key)."""
    keywords = {}
    for p in properties:
        if use is not None and not use(p):
            continue
        value = getattr(settings, p.attribute)
        if p.key == "lines.kinds":
            value = sorted(value)
        elif hasattr(value, "__len__") and not isinstance(value, str):
            value = tuple(float(v) for v in value)
        keywords[toon_schema.snake_case(p.key.split(".", 1)[1])] = value
    return keywords


def line_style(celray, keywords, warnings=None):
    accepted = _accepted_keywords(celray.LineStyle)
    if accepted:
        unknown = sorted(set(keywords) - accepted)
        if unknown and warnings is not None:
            warnings.append(f"this celray module's LineStyle does not take {', '.join(unknown)}")
        keywords = {k: v for k, v in keywords.items() if k in accepted}
    return celray.LineStyle(**keywords)


def apply(celray, scene, settings, warnings=None):
    """The scene settings' toon look, lines, shadows, samples and filter on a celray.Scene."""
    from . import properties
    scene.shadows = bool(settings.shadows)
    scene.toon = celray.Toon(**toon_schema.toon_keywords(properties.TOON_PROPERTIES, settings))
    scene.samples = int(settings.samples)
    if IMAGE_PROPERTIES and settings.use_filter:
        scene.filter = (settings.filter_type, float(settings.filter_width))
    if settings.lines:
        scene.lines = line_style(celray, line_keywords(settings, LINE_PROPERTIES), warnings)
    else:
        scene.lines = None


def object_line_style(celray, scene, lines):
    """An object's lines argument for add_object: None (the scene's), False, or a LineStyle."""
    if lines is None or lines is False:
        return lines
    return line_style(celray, lines)
