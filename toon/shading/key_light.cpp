#include "toon/shading/key_light.hpp"

#include "toon/shading/fill_light.hpp"
#include "toon/shading/shade_point.hpp"

namespace celray {

float keyLightIntensity(const LightView& key, float intensity, const glm::vec3& positionView) {
    return shade::keyLightScaled(key, intensity, positionView.x, positionView.y, positionView.z);
}

}  // namespace celray
