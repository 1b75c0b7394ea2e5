// The scalar instantiation of stepped ambient occlusion's darkening (shade_occlusion.inc), which
// the tracer applies to each lane after the toon colour, and its range checks.
#include <celray/toon_ao.hpp>

#include "toon/shading/field_check.hpp"
#include "toon/shading/shade_point.hpp"

namespace celray {

float occlusionKeep(const ToonAmbientOcclusion& ao, int step) { return shade::occlusionKeepOf(ao, float(step)); }

glm::vec3 occludedColor(const ToonAmbientOcclusion& ao, const glm::vec3& color, float blockedShare) {
    return shade::toVec3(shade::occludedColor(ao, shade::Rgb<float>{color.r, color.g, color.b}, blockedShare));
}

void validateAmbientOcclusion(const ToonAmbientOcclusion& ao, const std::string& source, const std::string& path) {
    checkFields(kAmbientOcclusionFields, ao, source, path);
}

}  // namespace celray
