#pragma once
// Private to toon/raster: the key light's intensity and cone uniforms (every variant of
// toon.frag declares them), in view space exactly as the tracer
// gets them (lightInView). A program without them (phong.frag, a user's) skips them.
#include <string>

#include <celray/scene.hpp>
#include "toon/shading/key_light.hpp"

namespace celray::raster {

// Calls set(name, value) for every key light uniform, value an int, a float or a glm::vec3.
template <class Set>
void forEachKeyLightUniform(const Scene& scene, Set&& set) {
    const LightView key = lightInView(scene.keyLight(), scene.camera.view());
    set(std::string("keyScales"), key.scales ? 1 : 0);
    set(std::string("keyIntensity"), key.intensity);
    set(std::string("keyIsSpot"), key.type == LightType::Spot ? 1 : 0);
    set(std::string("keySpotPosition"), key.position);
    set(std::string("keySpotDirection"), key.direction);
    set(std::string("keyCosInner"), key.cosInner);
    set(std::string("keyCosOuter"), key.cosOuter);
}

}  // namespace celray::raster
