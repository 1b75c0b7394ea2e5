#pragma once
// The material's seed uniforms as a field table (celray/parameter_table.hpp): each key is at the
// same time the scene file's key (objects[i].material.<key>) and the GLSL uniform's name
// (phong.frag, toon.frag). Kept here rather than beside Material, whose header the lights share.
#include <array>

#include <celray/material.hpp>
#include <celray/parameter_table.hpp>

namespace celray {

inline constexpr std::array<Field<Material>, 6> kMaterialFields = {
    fields::color("ambientColor", &Material::ambientColor, anyFinite(), "the seed's ambient colour"),
    fields::color("diffuseColor", &Material::diffuseColor, anyFinite(), "the seed's diffuse colour (times the texture)"),
    fields::color("specularColor", &Material::specularColor, anyFinite(), "the seed's specular colour (unused by its formula)"),
    fields::color("emissionColor", &Material::emissionColor, anyFinite(), "the seed's emission colour (unused by its formula)"),
    fields::number("opacity", &Material::opacity, between(0, 1),
                   "the share of the light the surface stops: 1 opaque, 0 invisible; below 1 blended over what lies behind, in depth order"),
    fields::number("shininess", &Material::shininess, anyFinite(), "the highlight band multiplies the colour by this"),
};

// The ray-traced material keys (objects[i].material.<key>): no GLSL uniform, so apart from the
// seed's table above, which the raster back end sets as uniforms one by one.
inline constexpr std::array<Field<Material>, 3> kTracedMaterialFields = {
    fields::number("mirror", &Material::mirror, between(0, 1), "the share of the toon colour replaced by what the mirror sees (trace only)"),
    fields::color("mirrorTint", &Material::mirrorTint, between(0, 1), "multiplies what the mirror sees"),
    fields::custom<Material>("glass", FieldType::Block, "a clean glass instead of the toon colour: {ior, tint} (trace only)"),
};

// material.glass.<key>; the block's presence turns the glass on.
inline constexpr std::array<Field<Glass>, 2> kGlassFields = {
    fields::number("ior", &Glass::ior, between(1, 4), "the index of refraction inside the glass (outside: 1)"),
    fields::color("tint", &Glass::tint, between(0, 1), "multiplies the refracted light at each crossing of the surface"),
};

}  // namespace celray
