#include "toon/shading/fill_light.hpp"

#include "toon/shading/shade_point.hpp"

namespace celray {

const char* lightTypeName(LightType type) {
    switch (type) {
        case LightType::Point: return "point";
        case LightType::Directional: return "directional";
        case LightType::Spot: return "spot";
    }
    return "point";
}

float glslSmoothstep(float edge0, float edge1, float x) { return shade::smoothstepLanes(edge0, edge1, x); }

float spotConeWeight(const glm::vec3& towards, const glm::vec3& direction, float cosOuter, float cosInner) {
    return shade::spotCone(towards.x, towards.y, towards.z, direction, cosOuter, cosInner);
}

float fillLightWeight(const LightView& light, const glm::vec3& normalView, const glm::vec3& positionView, float bandThreshold) {
    return shade::fillWeight(light, normalView.x, normalView.y, normalView.z, positionView.x, positionView.y, positionView.z, bandThreshold);
}

}  // namespace celray
