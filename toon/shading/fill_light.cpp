#include "toon/shading/fill_light.hpp"

#include <cmath>

namespace celray {

const char* lightTypeName(LightType type) {
    switch (type) {
        case LightType::Point: return "point";
        case LightType::Directional: return "directional";
        case LightType::Spot: return "spot";
    }
    return "point";
}

FillLightView fillLightInView(const FillLight& light, const glm::mat4& view) {
    FillLightView out;
    out.type = light.type;
    out.position = glm::vec3(view * glm::vec4(light.position, 1.0f));
    out.direction = glm::normalize(glm::mat3(view) * light.direction);
    out.radiance = light.color * light.intensity;
    out.cosInner = std::cos(glm::radians(light.innerAngle));
    out.cosOuter = std::cos(glm::radians(light.outerAngle));
    return out;
}

float glslSmoothstep(float edge0, float edge1, float x) {
    float t = (x - edge0) / (edge1 - edge0);
    t = std::fmin(std::fmax(t, 0.0f), 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float spotConeWeight(const glm::vec3& towards, const glm::vec3& direction, float cosOuter, float cosInner) {
    return glslSmoothstep(cosOuter, cosInner, -glm::dot(towards, direction));
}

float fillLightWeight(const FillLightView& light, const glm::vec3& normalView, const glm::vec3& positionView, float bandThreshold) {
    glm::vec3 towards = -light.direction;
    if (light.type != LightType::Directional) {
        const glm::vec3 d = light.position - positionView;
        const float len2 = glm::dot(d, d);
        if (!(len2 > 0.0f)) return 0.0f;  // the point is at the light: no direction to it
        towards = d / std::sqrt(len2);
    }
    float weight = glslSmoothstep(bandThreshold, bandThreshold + kFillStepWidth, glm::dot(normalView, towards));
    if (light.type == LightType::Spot) weight *= spotConeWeight(towards, light.direction, light.cosOuter, light.cosInner);
    return weight;
}

}  // namespace celray
