"""The toon look's Blender properties, made at registration from the library's parameter
declaration (celray.schema()), so every key the library declares for the toon block, its
highlight and its rim is a property and a panel row here without a line of its own.

Each group is sent only when its "custom" toggle is on (the preset's values otherwise), since a
Blender property always holds a value and the presets differ in what they set."""

from bpy.props import BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty, IntProperty

# (property prefix, toggle property, toggle label): the groups a panel shows and sends.
GROUPS = (
    ("", "use_custom_toon", "Custom bands"),
    ("", "use_custom_model", "Custom model"),
    ("highlight_", "use_custom_highlight", "Custom highlight"),
    ("rim_", "use_custom_rim", "Custom rim"),
)


def group_of(entry):
    """The group a schema entry belongs to (an index into GROUPS), or None: the seed's numbers, the
    general model's own numbers (its uniforms are the model's), its highlight and its rim."""
    block = entry["key"].rsplit(".", 1)[0]
    if block == "toon.highlight":
        return 2
    if block == "toon.rim":
        return 3
    if block == "toon" and entry["uniform"].startswith("model."):
        return 1
    if block == "toon" and entry["type"] == "float":
        return 0
    return None
# Shown on their own, always sent (not part of a group).
ALWAYS = ("toon.silhouetteLine",)
PRESET_KEY = "toon.preset"
NEW_SCENE_PRESET = "cel"


def snake_case(key):
    return "".join("_" + c.lower() if c.isupper() else c for c in key)


def _label(key):
    words = snake_case(key).split("_")
    return " ".join([words[0].capitalize()] + words[1:])


def _number_limits(entry):
    limits = {}
    cast = int if entry["type"] == "int" else float  # the schema gives every limit as a float
    if entry["min"] is not None:
        limits["min"] = cast(entry["min"])
    if entry["max"] is not None:
        limits["max"] = cast(entry["max"])
    elif entry["type"] == "float":
        limits["soft_max"] = max(2.0, 2.0 * float(entry["default"]))
    return limits


def blender_property(entry):
    """The bpy property for one schema entry, or None for a type Blender does not edit here."""
    name, doc, default = _label(entry["key"].rsplit(".", 1)[1]), entry["doc"], entry["default"]
    if entry["type"] == "float":
        return FloatProperty(name=name, description=doc, default=default, **_number_limits(entry))
    if entry["type"] == "int":
        return IntProperty(name=name, description=doc, default=default, **_number_limits(entry))
    if entry["type"] == "bool":
        # A block's "enabled" is sent only with its group on: on is what turning the group on means.
        return BoolProperty(name=name, description=doc, default=True if entry["key"].endswith(".enabled") else default)
    if entry["type"] == "color":
        return FloatVectorProperty(name=name, description=doc, subtype='COLOR', size=3, default=default, min=0.0,
                                   soft_max=1.0)
    if entry["type"] == "enum":
        return EnumProperty(name=name, description=doc, default=default,
                            items=[(c, c.capitalize(), c) for c in entry["choices"]])
    return None


class ToonProperty:
    """One schema key as a Blender property: its file key, property name and group."""
    __slots__ = ("key", "attribute", "group", "definition")

    def __init__(self, key, attribute, group, definition):
        self.key, self.attribute, self.group, self.definition = key, attribute, group, definition


def toon_properties(schema):
    """The add-on's toon properties from celray.schema(): the preset, the always-sent keys and each
    group's keys (not the ones a block reads with others, like a highlight's colour)."""
    found = []
    for entry in schema:
        key = entry["key"]
        block, last = key.rsplit(".", 1)
        if key == PRESET_KEY:
            # A new scene starts with the cel look (flat bands and its lines); seed stays selectable.
            default = NEW_SCENE_PRESET if NEW_SCENE_PRESET in entry["choices"] else entry["default"]
            found.append(ToonProperty(key, "toon_preset", None, EnumProperty(
                name="Toon preset", description=entry["doc"], default=default,
                items=[(c, c.capitalize(), c) for c in entry["choices"]])))
            continue
        if entry["custom"]:
            continue
        if key in ALWAYS:
            found.append(ToonProperty(key, snake_case(last), None, blender_property(entry)))
            continue
        group = group_of(entry)
        definition = blender_property(entry) if group is not None else None
        if definition is not None:
            prefix, toggle, _ = GROUPS[group]
            found.append(ToonProperty(key, prefix + snake_case(last), toggle, definition))
    return found


def annotations(properties):
    """The PropertyGroup annotations: each property, and each group's toggle."""
    result = {p.attribute: p.definition for p in properties}
    for _, toggle, label in GROUPS:
        result[toggle] = BoolProperty(name=label, default=False,
                                      description="Set these keys instead of taking the preset's")
    return result


def toon_keywords(properties, settings):
    """celray.Toon's keywords from the settings: the preset, the always-sent keys and the keys of
    each group whose toggle is on (a block's keys as a dict under the block's keyword)."""
    keywords = {"preset": getattr(settings, "toon_preset")}
    for p in properties:
        if p.attribute == "toon_preset":
            continue
        if p.group is not None and not getattr(settings, p.group):
            continue
        value = getattr(settings, p.attribute)
        if hasattr(value, "__len__") and not isinstance(value, str):
            value = tuple(float(v) for v in value)
        block, last = p.key.rsplit(".", 1)
        if block == "toon":
            keywords[snake_case(last)] = value
        else:
            keywords.setdefault(block.rsplit(".", 1)[1], {})[last] = value
    return keywords
