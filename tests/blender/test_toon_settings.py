"""The add-on's toon settings come from the celray module's parameter declaration: every key of
the toon block's numbers, its highlight and its rim is a property (so the general model's presets
and keys reach Blender without a property written by hand), and the export sends a group's keys
as celray.Toon's keywords when its toggle is on."""

import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402
from celray_toon import engine, properties, toon_schema  # noqa: E402

celray = engine.import_celray()
settings = bpy.context.scene.celray
schema = celray.schema()

preset_items = [item.identifier for item in type(settings).bl_rna.properties["toon_preset"].enum_items]
support.check(preset_items == celray.presets(), f"toon_preset lists {preset_items}, not the module's presets")
for entry in schema:
    block, last = entry["key"].rsplit(".", 1)
    prefix = {"toon.rim": "rim_", "toon.highlight": "highlight_"}.get(block)
    if prefix is None or entry["custom"]:
        continue
    name = prefix + toon_schema.snake_case(last)
    support.check(hasattr(settings, name), f"no property {name} for {entry['key']}")
support.check(abs(settings.rim_power - 1.0) < 1e-9, "rim_power's default is not the library's 1")

settings.toon_preset = 'cel'
settings.use_custom_rim = True
settings.rim_power = 2.0
settings.rim_threshold = 0.4
keywords = toon_schema.toon_keywords(properties.TOON_PROPERTIES, settings)
support.check(keywords["rim"]["power"] == 2.0, f"the export sends {keywords.get('rim')}")
toon = celray.Toon(**keywords)
support.check(toon.rim.power == 2.0 and abs(toon.rim.threshold - 0.4) < 1e-6, f"celray read {toon.rim!r}")
settings.use_custom_rim = False
support.check("rim" not in toon_schema.toon_keywords(properties.TOON_PROPERTIES, settings), "a group that is off is sent")
print(f"toon settings: {len(properties.TOON_PROPERTIES)} properties from celray.schema()")

# The override panels are table-driven: a key the schema lists per object or per material becomes
# a property with a toggle (made here from entries shaped as celray.schema()'s), and a lines.kinds
# entry's choices become the kinds offered (a new kind needs no line of the add-on's own).
from celray_toon import object_settings, scene_settings  # noqa: E402
template = next(e for e in schema if e["key"] == "toon.bandThreshold")
synthetic = [dict(template, key="objects[].toon.bandThreshold"), dict(template, key="materials[].rimWidth"),
             dict(template, key="toon.midScale")]
per_object = object_settings.override_properties(synthetic, object_settings.OBJECT_PREFIXES)
per_material = object_settings.override_properties(synthetic, object_settings.MATERIAL_PREFIXES)
support.check([(p.attribute, p.toggle) for p in per_object] == [("toon_band_threshold", "use_toon_band_threshold")],
              f"per-object overrides {[(p.attribute, p.toggle) for p in per_object]}")
support.check([p.attribute for p in per_material] == ["rim_width"], f"per-material {[p.attribute for p in per_material]}")
kinds_entry = next(e for e in schema if e["key"] == "lines.kinds")
support.check(scene_settings.line_kinds(dict(kinds_entry, choices=["outline", "contour"])) == ["outline", "contour"],
              "the schema's kinds are not the ones offered")
support.check(set(scene_settings.line_kinds(kinds_entry)) >= {"outline", "crease", "depth", "material"},
              f"kinds {scene_settings.line_kinds(kinds_entry)}")
offered = {i.identifier for i in type(settings).bl_rna.properties["line_kinds"].enum_items}
support.check(offered == set(scene_settings.line_kinds(kinds_entry)), f"the lines panel offers {offered}")
