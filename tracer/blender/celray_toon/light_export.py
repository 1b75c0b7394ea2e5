"""Blender's lights as celray's lights list: point, sun and spot as they are, area lights as spots
(or points) with a warning, each one's colour and energy as celray's colour and intensity.

The rule (tracer/blender/README.md, "Lights"): a light's *value* is what a white diffuse surface
facing it shows in Cycles and EEVEE at the centre of the scene's objects (celray's lights do not
fall off with distance, so one distance stands for the scene): a sun's Strength, a point, spot or
area light's Power / (4 pi^2 d^2). celray's intensity is that value over the one the factory
startup's 1000 W point light gives the factory cube, so that scene lights as celray's default
(intensity 1, the seed's own light) does, and every other light keeps its ratio to it.

The key light (the one that drives the toon bands) is the light whose "Key light" toggle is on,
else the brightest (value times the colour's luminance); the rest are fill lights.
"""

import math

import numpy as np

# The factory startup's Light (1000 W at its location) seen from the factory cube's centre.
FACTORY_LIGHT_POWER = 1000.0
FACTORY_LIGHT_LOCATION = (4.076245307922363, 1.0054539442062378, 5.903861999511719)
REFERENCE_VALUE = FACTORY_LIGHT_POWER / (4.0 * math.pi ** 2 * sum(c * c for c in FACTORY_LIGHT_LOCATION))
MAX_LIGHTS = 8  # celray's kMaxLights: the key light and its fill lights together
# Blender's own headlight-free default when a scene has no light: up and to the right, behind the camera.
HEADLIGHT_DIRECTION = (0.4, 0.5, 0.77)


def luminance(color):
    return 0.2126 * color[0] + 0.7152 * color[1] + 0.0722 * color[2]


def light_value(light_type, energy, position, centre):
    """What a white diffuse surface facing the light shows at `centre` (Blender's units)."""
    if light_type == 'SUN':
        return float(energy)
    distance_squared = max(float(np.sum((np.asarray(position) - np.asarray(centre)) ** 2)), 1e-6)
    return float(energy) / (4.0 * math.pi ** 2 * distance_squared)


def intensity_of(value):
    return value / REFERENCE_VALUE


def _entry(obj, centre, warnings):
    data = obj.data
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    position = tuple(matrix[:3, 3])
    axis = matrix[:3, :3] @ np.array([0.0, 0.0, -1.0])
    norm = float(np.linalg.norm(axis))
    direction = tuple(axis / norm) if norm > 0 else (0.0, 0.0, -1.0)
    entry = {"color": tuple(float(c) for c in data.color),
             "intensity": intensity_of(light_value(data.type, data.energy, position, centre))}
    if data.type == 'SUN':
        entry.update(type="directional", direction=direction)
    elif data.type == 'POINT':
        entry.update(type="point", position=position)
    elif data.type == 'SPOT':
        outer = min(90.0, math.degrees(data.spot_size) / 2.0)
        # Blender's blend softens the cone's edge over that fraction of it.
        inner = min(outer * (1.0 - float(data.spot_blend)), outer * 0.999)
        entry.update(type="spot", position=position, direction=direction, outer_angle=outer, inner_angle=inner)
    elif data.type == 'AREA':
        spread = math.degrees(getattr(data, "spread", math.pi)) / 2.0
        outer = min(89.0, spread)
        entry.update(type="spot", position=position, direction=direction, outer_angle=outer, inner_angle=0.0)
        warnings.append(f"area light '{obj.name}' is rendered as a spot light of {outer:.0f} degrees at its centre")
    else:
        warnings.append(f"light '{obj.name}' ({data.type.lower()}) is ignored")
        return None
    if not data.use_shadow:
        entry["shadows"] = False  # otherwise the scene's "Shadows"
    return entry


def export_lights(depsgraph, centre, camera_view, warnings):
    """celray's lights list (dicts of celray.Light's keywords), the key light first."""
    lights = []
    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type == 'LIGHT':
            lights.append(obj)
    lights.sort(key=lambda o: o.name)  # stable whatever the depsgraph's order
    entries = []
    for obj in lights:
        entry = _entry(obj, centre, warnings)
        if entry is None:
            continue
        brightness = entry["intensity"] * luminance(entry["color"])
        # The toggle as set on the light (an evaluated copy does not always carry add-on properties).
        toggled = bool(getattr(getattr(obj.original.data, "celray", None), "key", False))
        entries.append((not toggled, -brightness, obj.name, entry))
    if not entries:
        camera_world = np.linalg.inv(camera_view)
        point = camera_world @ np.array([*HEADLIGHT_DIRECTION, 1.0])
        warnings.append("the scene has no light: a light behind the camera is used")
        return [{"type": "point", "position": tuple(point[:3]), "color": (1.0, 1.0, 1.0), "intensity": 1.0}]
    keys = [e for e in entries if not e[0]]
    if len(keys) > 1:
        warnings.append(f"several lights are marked as the key light; '{sorted(e[2] for e in keys)[0]}' is")
    entries.sort()
    if len(entries) > MAX_LIGHTS:
        dropped = ", ".join(f"'{e[2]}'" for e in entries[MAX_LIGHTS:])
        warnings.append(f"celray renders at most {MAX_LIGHTS} lights: the dimmest are dropped ({dropped})")
        entries = entries[:MAX_LIGHTS]
    result = [e[3] for e in entries]
    result[0]["key"] = True
    return result
