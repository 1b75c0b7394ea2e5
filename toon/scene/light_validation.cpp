// The rules of a Light, held by the data model: the scene file's reader checks only the shape of
// a "lights" entry (keys, types) and leaves the values to these, so a file, a C++ host and Python
// get the same message naming the same field.
#include <celray/lights.hpp>

#include <cmath>
#include <sstream>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>

namespace celray {

namespace {

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

}  // namespace

void validateLight(const Light& light, const std::string& source, const std::string& where) {
    const auto fail = [&](const char* field, const std::string& what) {
        throw fileError(source, (where.empty() ? std::string() : where + ".") + field + ": " + what);
    };
    if (light.positioned()) {
        if (!finite3(light.position)) fail("position", "must be finite");
        const float far = std::fmax(std::fabs(light.position.x), std::fmax(std::fabs(light.position.y), std::fabs(light.position.z)));
        if (!(far <= kMaxViewCoordinate))
            fail("position", "coordinate " + number(far) + " is beyond +-" + number(kMaxViewCoordinate));
    }
    if (light.aimed()) {
        if (!finite3(light.direction)) fail("direction", "must be finite");
        if (!(glm::dot(light.direction, light.direction) > 0.0f)) fail("direction", "must not be the zero vector");
    }
    if (!finite3(light.color)) fail("color", "must be finite");
    if (!(light.color.r >= 0.0f && light.color.g >= 0.0f && light.color.b >= 0.0f)) fail("color", "components must not be negative");
    if (!std::isfinite(light.intensity)) fail("intensity", "must be finite");
    if (!(light.intensity >= 0.0f)) fail("intensity", "must not be negative");
    if (!std::isfinite(light.ambientStrength)) fail("ambientStrength", "must be finite");
    if (light.type == LightType::Spot && !(light.innerAngle >= 0.0f && light.innerAngle < light.outerAngle && light.outerAngle <= 90.0f))
        fail("outerAngle", "need 0 <= innerAngle < outerAngle <= 90 (degrees)");
}

void validateLights(const std::vector<Light>& lights, const std::string& source) {
    if (lights.empty()) throw fileError(source, "lights: empty; the first light is the key light, and one must drive the bands");
    if (lights.size() > std::size_t(kMaxLights))
        throw fileError(source, "lights: " + std::to_string(lights.size()) + " lights; celray draws at most " + std::to_string(kMaxLights));
    for (std::size_t i = 0; i < lights.size(); ++i) validateLight(lights[i], source, "lights[" + std::to_string(i) + "]");
}

}  // namespace celray
