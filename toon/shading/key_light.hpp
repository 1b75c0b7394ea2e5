#pragma once
// What the key light's intensity and cone do to the band intensity, the one value the toon shading
// reads (bands, highlight, ramp, rim's lit side, shadows):
//
//   I    = max(0, N.L) * intensity * cone
//   cone = smoothstep(cos(outerAngle), cos(innerAngle), dot(-T, direction))   a spot key, else 1
//
// L is the key light's direction under the preset's lighting mode (toon_shading.hpp); T, as for a
// fill light (fill_light.hpp), is always normalize(position - P), the real way to the spot from the
// point, so a spot key lights its cone in the seed's lighting mode too. One rule, written once in
// shade_point.inc (keyLightScaled) for the scalar reference and the tracer's lanes alike, that the
// GLSL (toon.frag, every variant: keyLightIntensity) mirrors statement for statement. A key of
// intensity 1 without a cone is the seed's light: `scales` is false and I is max(0, N.L) untouched, no work added.
#include <glm/glm.hpp>

#include <celray/lights.hpp>
#include "toon/shading/light_view.hpp"

namespace celray {

// Whether the light's intensity or cone changes the band intensity (the seed's light does not).
inline bool keyLightScales(const Light& light) { return light.intensity != 1.0f || light.type == LightType::Spot; }

// The band intensity from max(0, N.L) at the view-space point: the formula above. Zero at the spot's
// own position (no direction from it).
float keyLightIntensity(const LightView& key, float intensity, const glm::vec3& positionView);

}  // namespace celray
