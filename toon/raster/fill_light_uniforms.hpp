#pragma once
// Private to toon/raster: the uniforms of the scene's fill lights (toon.frag's colour
// variants declare them), in view space exactly as the tracer gets them (lightInView).
#include <string>

#include <celray/scene.hpp>
#include "toon/shading/fill_light.hpp"

namespace celray::raster {

// Calls set(name, value) for fillLightCount and every element of the fill-light arrays, value an
// int, a float or a glm::vec3.
template <class Set>
void forEachFillLightUniform(const Scene& scene, Set&& set) {
    set(std::string("fillLightCount"), int(scene.fillLightCount()));
    const glm::mat4 view = scene.camera.view();
    for (std::size_t i = 0; i < scene.fillLightCount(); ++i) {
        const LightView l = lightInView(scene.lights[i + 1], view);
        const auto name = [i](const char* array) { return std::string(array) + "[" + std::to_string(i) + "]"; };
        set(name("fillLightType"), int(l.type == LightType::Point ? 0 : l.type == LightType::Directional ? 1 : 2));
        set(name("fillLightPosition"), l.position);
        set(name("fillLightDirection"), l.direction);
        set(name("fillLightRadiance"), l.radiance);
        set(name("fillLightCosInner"), l.cosInner);
        set(name("fillLightCosOuter"), l.cosOuter);
    }
}

}  // namespace celray::raster
