#include "toon/shading/key_light.hpp"

#include <cmath>

#include "toon/shading/fill_light.hpp"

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
    if (!key.scales) return intensity;
    float scaled = intensity * key.intensity;
    if (key.spot) {
        const glm::vec3 d = key.position - positionView;
        const float len2 = glm::dot(d, d);
        if (!(len2 > 0.0f)) return 0.0f;
        scaled *= spotConeWeight(d / std::sqrt(len2), key.direction, key.cosOuter, key.cosInner);
    }
    return scaled;
}

}  // namespace celray
