"""Blender materials as celray's material uniforms: the Principled BSDF's Base Color (a value or an
Image Texture node), Emission and Alpha; the material's own "celray" panel; the viewport colour.

The mapping table is in tracer/blender/README.md ("Materials"). A node setup this cannot map
gets one warning naming the material and the viewport colour instead, never a silent grey.
"""

import os

import numpy as np

from . import object_settings

# Blender's Image Texture extension -> celray's texture wrap (CLIP has no celray equivalent: the
# edge texel, as EXTEND, documented).
WRAP_OF_EXTENSION = {'REPEAT': "repeat", 'EXTEND': "clamp", 'CLIP': "clamp", 'MIRROR': "mirror"}
DEFAULT_GREY = (0.8, 0.8, 0.8, 1.0)
# The UV map an unlinked texture reads in Blender's renders: the one marked active for render.
RENDER_UV_MAP = ""


class MaterialExport:
    """What one Blender material gives celray: its uniforms, an optional texture and the UV map
    that texture reads (RENDER_UV_MAP: the mesh's active render one; None: no texture)."""

    __slots__ = ("uniforms", "texture", "uv_map", "name", "pass_index", "overrides")

    def __init__(self, uniforms, texture=None, uv_map=None, name="", pass_index=0, overrides=None):
        self.uniforms, self.texture, self.uv_map = uniforms, texture, uv_map
        self.name, self.pass_index = name, pass_index
        self.overrides = overrides or {}  # the schema's per-material keys set in the panel

    def key(self):
        return (tuple(sorted((k, tuple(v) if isinstance(v, tuple) else v) for k, v in self.uniforms.items())),
                self.texture, repr(sorted(self.overrides.items())))


def _viewport_uniforms(viewport, settings):
    factor = 0.125 if settings is None else settings.ambient_factor
    diffuse = tuple(float(c) for c in viewport[:3])
    return {"diffuse": diffuse, "ambient": tuple(factor * c for c in diffuse), "opacity": float(viewport[3])}


def _common(settings, uniforms):
    uniforms.setdefault("specular", (1.0, 1.0, 1.0) if settings is None else tuple(settings.specular))
    uniforms.setdefault("emission", (0.0, 0.0, 0.0) if settings is None else tuple(settings.emission))
    uniforms["shininess"] = 2.5 if settings is None else float(settings.shininess)
    return uniforms


def _surface_node(tree):
    """The node feeding the active Material Output's Surface (EEVEE's or both engines')."""
    outputs = [n for n in tree.nodes if n.bl_idname == 'ShaderNodeOutputMaterial' and n.target in {'ALL', 'EEVEE'}]
    active = [n for n in outputs if n.is_active_output] or outputs
    if not active:
        return None
    surface = active[0].inputs.get("Surface")
    if surface is None or not surface.is_linked:
        return None
    return surface.links[0].from_node


def _linked_from(socket):
    return (socket.links[0].from_node, socket.links[0].from_socket) if socket.is_linked else (None, None)


class TextureWriter:
    """Blender images as files celray reads: the pixels Blender shades with, written once per image
    into a folder of the render (8-bit PNG). In scene-linear output an sRGB image is linearised, so
    a texel shades as a Base Color of the same value does; with "As celray's PNG" it stays as stored."""

    def __init__(self, folder, write_image, linear):
        self.folder, self.write_image, self.linear, self.written = folder, write_image, linear, {}

    def path_of(self, image):
        if image.name in self.written:
            return self.written[image.name]
        width, height = image.size
        if width == 0 or height == 0:
            raise ValueError(f"image '{image.name}' has no pixels (missing file?)")
        pixels = np.empty(width * height * image.channels, dtype=np.float32)
        image.pixels.foreach_get(pixels)
        pixels = pixels.reshape(height, width, image.channels)[::-1]  # Blender's rows are bottom-up
        rgb = np.clip(pixels[..., :3] if image.channels >= 3 else np.repeat(pixels[..., :1], 3, axis=2), 0.0, 1.0)
        srgb_stored = not image.is_float and image.colorspace_settings.name == 'sRGB'
        if self.linear and srgb_stored:
            rgb = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
        elif not self.linear and not srgb_stored:
            rgb = np.where(rgb <= 0.0031308, rgb * 12.92, 1.055 * rgb ** (1 / 2.4) - 0.055)
        path = os.path.join(self.folder, f"texture{len(self.written)}.png")
        self.write_image(np.ascontiguousarray(np.round(rgb * 255.0).astype(np.uint8)), path)
        self.written[image.name] = path
        return path


def _principled(material, node, textures, warn):
    """The Principled BSDF's uniforms, or None (with the reason warned) when it cannot be mapped."""
    settings = material.celray
    base = node.inputs["Base Color"]
    uniforms, texture, uv_map = {}, None, None
    source, socket = _linked_from(base)
    if source is None:
        diffuse = tuple(float(c) for c in base.default_value[:3])
    elif source.bl_idname == 'ShaderNodeTexImage' and socket.name == "Color" and source.image is not None:
        vector, vector_socket = _linked_from(source.inputs["Vector"])
        if vector is None or (vector.bl_idname == 'ShaderNodeTexCoord' and vector_socket.name == "UV"):
            uv_map = RENDER_UV_MAP
        elif vector.bl_idname == 'ShaderNodeUVMap':
            uv_map = vector.uv_map or RENDER_UV_MAP
        else:
            warn(f"material '{material.name}': the image texture's Vector comes from a {vector.bl_label} node "
                 "(celray reads a UV map only): the viewport colour is used")
            return None
        try:
            if textures is None:
                raise ValueError("no texture folder was given to the export")
            path = textures.path_of(source.image)
        except ValueError as error:
            warn(f"material '{material.name}': {error}: the viewport colour is used")
            return None
        wrap = WRAP_OF_EXTENSION.get(source.extension, "repeat")
        texture = (path, wrap)
        diffuse = (1.0, 1.0, 1.0)  # celray multiplies the texture by the diffuse colour
        alpha_node, _ = _linked_from(node.inputs["Alpha"])
        if alpha_node is not None and alpha_node == source:
            warn(f"material '{material.name}': the texture's alpha is not rendered (celray's textures are opaque)")
    else:
        warn(f"material '{material.name}': Base Color comes from a {source.bl_label} node "
             "(celray maps a value or an Image Texture): the viewport colour is used")
        return None
    uniforms["diffuse"] = diffuse
    uniforms["ambient"] = tuple(settings.ambient_factor * c for c in diffuse)
    alpha = node.inputs["Alpha"]
    uniforms["opacity"] = 1.0 if alpha.is_linked else float(alpha.default_value)
    emission, strength = node.inputs["Emission"], node.inputs["Emission Strength"]
    if not emission.is_linked and not strength.is_linked:
        uniforms["emission"] = tuple(float(strength.default_value) * float(c) for c in emission.default_value[:3])
    return uniforms, texture, uv_map


def material_export(material, textures, warn):
    """A MaterialExport for a Blender material (None: an empty slot, Blender's default grey)."""
    if material is None:
        return MaterialExport(_common(None, _viewport_uniforms(DEFAULT_GREY, None)))
    material = getattr(material, "original", material)  # the settings as the user set them
    settings = material.celray
    meta = {"name": material.name, "pass_index": int(material.pass_index),
            "overrides": object_settings.overrides(material, object_settings.MATERIAL_OVERRIDES)}
    if settings.source == 'PANEL':
        uniforms = {"diffuse": tuple(settings.diffuse), "ambient": tuple(settings.ambient),
                    "opacity": float(settings.opacity)}
        return MaterialExport(_common(settings, uniforms), **meta)
    if settings.source == 'NODES' and material.use_nodes and material.node_tree is not None:
        node = _surface_node(material.node_tree)
        if node is not None and node.bl_idname == 'ShaderNodeBsdfPrincipled':
            mapped = _principled(material, node, textures, warn)
            if mapped is not None:
                uniforms, texture, uv_map = mapped
                return MaterialExport(_common(settings, uniforms), texture, uv_map, **meta)
        elif node is not None and node.bl_idname == 'ShaderNodeEmission':
            colour = node.inputs["Color"]
            if not colour.is_linked:
                value = tuple(float(c) for c in colour.default_value[:3])
                strength = float(node.inputs["Strength"].default_value)
                uniforms = {"diffuse": value, "ambient": value, "opacity": 1.0,
                            "emission": tuple(strength * c for c in value)}
                return MaterialExport(_common(settings, uniforms), **meta)
            warn(f"material '{material.name}': the Emission shader's colour is linked: the viewport colour is used")
        else:
            what = "nothing" if node is None else f"a {node.bl_label} node"
            warn(f"material '{material.name}': the surface is {what} (celray maps a Principled BSDF): "
                 "the viewport colour is used")
    return MaterialExport(_common(settings, _viewport_uniforms(tuple(material.diffuse_color), settings)), **meta)
