#include "toon/shading/light_view.hpp"

#include <cmath>

#include "toon/shading/key_light.hpp"

namespace celray {

LightView lightInView(const Light& light, const glm::mat4& view) {
    LightView out;
    out.type = light.type;
    out.position = glm::vec3(view * glm::vec4(light.position, 1.0f));
    out.direction = glm::normalize(glm::mat3(view) * light.direction);
    out.radiance = light.color * light.intensity;
    out.intensity = light.intensity;
    out.cosInner = std::cos(glm::radians(light.innerAngle));
    out.cosOuter = std::cos(glm::radians(light.outerAngle));
    out.scales = keyLightScales(light);
    return out;
}

}  // namespace celray
