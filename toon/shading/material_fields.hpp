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

}  // namespace celray
