#include "tracer/scene/camera.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tracer/scene/error.hpp"

namespace celray {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(int width, int height) const {
    return glm::perspective(glm::radians(fovy), float(width) / float(height), near, far);
}

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void validateCamera(const Camera& camera, const std::string& source) {
    auto fail = [&](const std::string& what) { throw fileError(source, "camera: " + what); };
    if (!finite(camera.eye) || !finite(camera.target) || !finite(camera.up)) fail("eye, target and up must be finite");
    if (!std::isfinite(camera.fovy) || !std::isfinite(camera.near) || !std::isfinite(camera.far))
        fail("fovy, near and far must be finite");
    const glm::vec3 forward = camera.target - camera.eye;
    if (glm::length(forward) <= 0.0f) fail("eye and target are the same point");
    if (glm::length(camera.up) <= 0.0f) fail("up is the zero vector");
    const float sine = glm::length(glm::cross(glm::normalize(forward), glm::normalize(camera.up)));
    if (sine < 1e-6f) fail("up is parallel to the view direction");
    if (!(camera.fovy > 0.0f && camera.fovy < 180.0f)) fail("fovy must be in (0, 180) degrees, got " + std::to_string(camera.fovy));
    if (!(camera.near > 0.0f)) fail("near must be > 0, got " + std::to_string(camera.near));
    if (!(camera.far > camera.near)) fail("far must be > near");
}

}  // namespace celray
