#include "toon/shading/key_light.hpp"

#include <cmath>

#include "toon/shading/fill_light.hpp"
#include "toon/shading/shade_point.hpp"

namespace celray {

KeyLightView keyLightInView(const Light& light, const glm::mat4& view) {
    KeyLightView out;
    out.scales = keyLightScales(light);
    out.intensity = light.intensity;
    if (light.spot) {
        // As fillLightInView computes a fill spot's numbers, so the two cones round alike.
        out.spot = true;
        out.position = glm::vec3(view * glm::vec4(glm::vec3(light.position), 1.0f));
        out.direction = glm::normalize(glm::mat3(view) * light.spot->direction);
        out.cosInner = std::cos(glm::radians(light.spot->innerAngle));
        out.cosOuter = std::cos(glm::radians(light.spot->outerAngle));
    }
    return out;
}

float keyLightIntensity(const KeyLightView& key, float intensity, const glm::vec3& positionView) {
    return shade::keyLightScaled(key, intensity, positionView.x, positionView.y, positionView.z);
}

}  // namespace celray
