#pragma once
// A light as shading reads it: view space, per render, the same numbers for the key light
// (key_light.hpp: its intensity and cone scale the band intensity) and a fill light
// (fill_light.hpp: its own flat term). The tracer's lanes, the scalar reference and the raster
// uniforms all take their numbers from lightInView, so the back ends round alike.
#include <glm/glm.hpp>

#include <celray/lights.hpp>

namespace celray {

struct LightView {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};   // view space (point, spot)
    glm::vec3 direction{0.0f};  // view space, unit, the way the light travels (directional, spot)
    glm::vec3 radiance{0.0f};   // color * intensity: a fill light's term
    float intensity = 1.0f;
    float cosInner = 1.0f, cosOuter = 0.0f;
    // The key light's: intensity != 1 or a cone, so the band intensity is scaled (the seed's light
    // does not: the default view is the seed's key).
    bool scales = false;
};

LightView lightInView(const Light& light, const glm::mat4& view);

}  // namespace celray
