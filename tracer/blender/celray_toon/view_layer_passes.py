"""celray's render passes as Blender's: registered on the view layer by update_render_passes, so
they reach the compositor's Render Layers node and the multilayer EXR as Cycles' passes do, each
switched by Blender's own pass toggle where it has one (Z, Normal, Object and Material Index,
Shadow, Cryptomatte Object / Material and its levels) and by the view layer's celray toggles
otherwise (line, line per kind, band, intensity).

Values are Cycles' where Cycles has the pass: Depth is the view depth with 1e10 on the background,
Normal the world-space shading normal, IndexOB / IndexMA the objects' and materials' Pass Index,
Cryptomatte with its manifest in the result's metadata under the view layer's name."""

import json

import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty, PointerProperty

# The kinds a "Line per kind" pass can show: the schema's (scene_settings.line_kinds), set by register().
LINE_KINDS = ["outline", "crease", "depth", "material"]
BACKGROUND_DEPTH = 1e10  # what Cycles writes where no surface is


def _kinds_property():
    return EnumProperty(name="Line per kind", options={'ENUM_FLAG'}, default=set(),
                        items=[(k, k.replace("-", " ").capitalize(), f"coverage of the {k} lines alone")
                               for k in LINE_KINDS])


class CelrayViewLayerSettings(bpy.types.PropertyGroup):
    use_pass_line: BoolProperty(name="Line", default=False, description="Feature-line coverage, all kinds")
    line_kinds: _kinds_property()
    use_pass_band: BoolProperty(name="Band", default=False, description="The toon band: 0 low, 1 mid, 2 highlight")
    use_pass_intensity: BoolProperty(name="Intensity", default=False,
                                     description="The toon intensity max(0, N.L) after the shadow test")


class BlenderPass:
    __slots__ = ("name", "channels", "chanid", "kind", "aov")

    def __init__(self, name, channels, chanid, kind, aov):
        self.name, self.channels, self.chanid, self.kind, self.aov = name, channels, chanid, kind, aov


def crypto_pass_count(view_layer):
    return (int(view_layer.pass_cryptomatte_depth) + 1) // 2


def enabled_passes(view_layer):
    """The passes this view layer asks for, beside Combined."""
    own = view_layer.celray
    passes = []
    if view_layer.use_pass_z:
        passes.append(BlenderPass("Depth", 1, "Z", 'VALUE', "Z"))
    if view_layer.use_pass_normal:
        passes.append(BlenderPass("Normal", 3, "XYZ", 'VECTOR', "N"))
    if view_layer.use_pass_object_index:
        passes.append(BlenderPass("IndexOB", 1, "X", 'VALUE', "objectId"))
    if view_layer.use_pass_material_index:
        passes.append(BlenderPass("IndexMA", 1, "X", 'VALUE', "materialId"))
    if view_layer.use_pass_shadow:
        passes.append(BlenderPass("Shadow", 1, "X", 'VALUE', "shadow"))
    if own.use_pass_line:
        passes.append(BlenderPass("Line", 1, "X", 'VALUE', "line"))
    for kind in LINE_KINDS:
        if kind in own.line_kinds:
            passes.append(BlenderPass(f"Line {kind.capitalize()}", 1, "X", 'VALUE', "line." + kind))
    if own.use_pass_band:
        passes.append(BlenderPass("Band", 1, "X", 'VALUE', "band"))
    if own.use_pass_intensity:
        passes.append(BlenderPass("Intensity", 1, "X", 'VALUE', "intensity"))
    for toggle, prefix in (("use_pass_cryptomatte_object", "CryptoObject"),
                           ("use_pass_cryptomatte_material", "CryptoMaterial")):
        if getattr(view_layer, toggle):
            for level in range(crypto_pass_count(view_layer)):
                passes.append(BlenderPass(f"{prefix}{level:02d}", 4, "RGBA", 'COLOR', prefix))
    return passes


def register_passes(engine, scene, view_layer):
    engine.register_pass(scene, view_layer, "Combined", 4, "RGBA", 'COLOR')
    for p in enabled_passes(view_layer):
        engine.register_pass(scene, view_layer, p.name, p.channels, p.chanid, p.kind)


def wanted_aovs(passes):
    return sorted({p.aov.split(".", 1)[0] for p in passes})


def _plane(channels, name, shape):
    plane = channels.get(name)
    return np.zeros(shape, np.float32) if plane is None else np.asarray(plane, dtype=np.float32)


def pass_values(p, channels, context):
    """A Blender pass's pixels, (H, W, C) top-down, from celray's channels."""
    shape = channels["R"].shape
    if p.aov == "Z":
        z = _plane(channels, "Z", shape).copy()
        z[~np.isfinite(z)] = BACKGROUND_DEPTH
        return z[..., None]
    if p.aov == "N":
        view_normal = np.stack([_plane(channels, f"N.{a}", shape) for a in "XYZ"], axis=-1)
        rotation = context["view"][:3, :3]  # world -> camera; its transpose takes normals back
        return (view_normal @ rotation).astype(np.float32)
    if p.aov == "objectId":
        ids = _plane(channels, "objectId", shape).astype(np.int64)
        table = np.asarray(context["object_pass_index"] + [0], dtype=np.float32)  # -1 (background) -> 0
        return table[ids][..., None]
    if p.aov == "materialId":
        ids = _plane(channels, "materialId", shape).astype(np.int64)
        table = np.asarray(context["material_pass_index"] + [0], dtype=np.float32)
        return table[np.clip(ids, -1, len(table) - 2)][..., None]
    if p.aov in ("CryptoObject", "CryptoMaterial"):
        level = p.name[len(p.aov):]
        return np.stack([_plane(channels, f"{p.aov}{level}.{c}", shape) for c in "RGBA"], axis=-1)
    return _plane(channels, p.aov, shape)[..., None]


def murmur3_32(data, seed=0):
    """MurmurHash3 (x86, 32 bit), Cryptomatte's hash, for the metadata keys of a layer name."""
    c1, c2, h, length = 0xcc9e2d51, 0x1b873593, seed, len(data)
    rotl = lambda x, r: ((x << r) | (x >> (32 - r))) & 0xffffffff  # noqa: E731
    for i in range(0, length - length % 4, 4):
        k = int.from_bytes(data[i:i + 4], "little")
        k = rotl((k * c1) & 0xffffffff, 15) * c2 & 0xffffffff
        h = (rotl(h ^ k, 13) * 5 + 0xe6546b64) & 0xffffffff
    tail, k = data[length - length % 4:], 0
    for i, byte in enumerate(tail):
        k |= byte << (8 * i)
    if tail:
        h ^= rotl((k * c1) & 0xffffffff, 15) * c2 & 0xffffffff
    h ^= length
    h = ((h ^ (h >> 16)) * 0x85ebca6b) & 0xffffffff
    h = ((h ^ (h >> 13)) * 0xc2b2ae35) & 0xffffffff
    return h ^ (h >> 16)


def cryptomatte_metadata(header, view_layer_name):
    """celray's Cryptomatte attributes renamed to the view layer's layers ("ViewLayer.CryptoObject"),
    the keys Blender's compositor and EXR readers look them up by."""
    fields = {}
    layers = {}
    for key, value in header.items():
        parts = key.split("/")
        if len(parts) == 3 and parts[0] == "cryptomatte":
            layers.setdefault(parts[1], {})[parts[2]] = value
    for values in layers.values():
        name = f"{view_layer_name}.{values.get('name', '')}"
        key = f"{murmur3_32(name.encode()):08x}"[:7]
        for field, value in values.items():
            fields[f"cryptomatte/{key}/{field}"] = name if field == "name" else value
    return fields


def manifest_names(fields):
    """{layer name: {name: hash}} from cryptomatte metadata (for checks)."""
    names = {}
    for key, value in fields.items():
        if key.endswith("/manifest"):
            layer = fields[key.replace("/manifest", "/name")]
            names[layer] = json.loads(value)
    return names


def register(kinds=None):
    if kinds:
        LINE_KINDS[:] = kinds
        CelrayViewLayerSettings.__annotations__["line_kinds"] = _kinds_property()
    bpy.utils.register_class(CelrayViewLayerSettings)
    bpy.types.ViewLayer.celray = PointerProperty(type=CelrayViewLayerSettings)


def unregister():
    del bpy.types.ViewLayer.celray
    bpy.utils.unregister_class(CelrayViewLayerSettings)
