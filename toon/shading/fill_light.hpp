#pragma once
// The term one fill light (any light of the scene's "lights" but the key) adds to a point's colour,
// after the key light's toon colour. One rule, written once in shade_point.inc (fillWeight) for
// the scalar reference and the tracer's lanes alike, that the GLSL (toon.frag's colour variants)
// mirrors statement for statement:
//
//   L      = normalize(position - P)                        point and spot lights
//          = -direction                                     directional lights
//   step   = smoothstep(b, b + kFillStepWidth, N.L)         b: the preset's bandThreshold
//   cone   = smoothstep(cos(outerAngle), cos(innerAngle), dot(-L, direction))   spot lights, else 1
//   term   = diffuse * (color * intensity) * (step * cone)  zero where its shadow ray is blocked
//
// A flat step, not N.L: a fill light lights the part of a surface facing it as one more flat band
// (anti-aliased over kFillStepWidth of N.L, which also keeps the two back ends within rounding of
// each other at its edge). No distance falloff, as the key light has none. The terms of several
// fill lights are added in list order, so the sum is the same whatever thread shades the point.
#include <glm/glm.hpp>

#include <celray/lights.hpp>
#include "toon/shading/light_view.hpp"

namespace celray {

inline constexpr float kFillStepWidth = 0.05f;

// GLSL's smoothstep: t = clamp((x - e0) / (e1 - e0), 0, 1), t * t * (3 - 2 * t).
float glslSmoothstep(float edge0, float edge1, float x);

// A spot's cone for a point whose unit direction towards the light is `towards`, `direction` the
// spot's unit axis (the way the light travels): smoothstep(cosOuter, cosInner, -dot(towards,
// direction)). The key light's cone (key_light.hpp) is this same function.
float spotConeWeight(const glm::vec3& towards, const glm::vec3& direction, float cosOuter, float cosInner);

// step * cone for a point at positionView with unit normal normalView (0 where the light does not
// reach it); bandThreshold is the preset's.
float fillLightWeight(const LightView& light, const glm::vec3& normalView, const glm::vec3& positionView, float bandThreshold);

// diffuse * radiance * weight, the colour the light adds.
inline glm::vec3 fillLightTerm(const LightView& light, const glm::vec3& diffuse, float weight) {
    return diffuse * light.radiance * weight;
}

}  // namespace celray
