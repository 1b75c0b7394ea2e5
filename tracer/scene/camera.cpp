#include "tracer/scene/camera.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tracer/scene/error.hpp"

namespace celray {

glm::mat4 Camera::view() const { return explicitMatrices ? viewMatrix : glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(int width, int height) const {
    if (explicitMatrices) return projectionMatrix;
    return glm::perspective(glm::radians(fovy), float(width) / float(height), near, far);
}

Camera Camera::fromMatrices(const glm::mat4& view, const glm::mat4& projection) {
    Camera camera;
    camera.explicitMatrices = true;
    camera.viewMatrix = view;
    camera.projectionMatrix = projection;
    const glm::mat4 inverseView = glm::inverse(view);
    camera.eye = glm::vec3(inverseView[3]);
    camera.target = camera.eye - glm::vec3(inverseView[2]);
    camera.up = glm::vec3(inverseView[1]);
    return camera;
}

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void validateCamera(const Camera& camera, const std::string& source) {
    auto fail = [&](const std::string& what) { throw fileError(source, "camera: " + what); };
    if (camera.explicitMatrices) {
        const float dv = glm::determinant(camera.viewMatrix), dp = glm::determinant(camera.projectionMatrix);
        if (!std::isfinite(dv) || !std::isfinite(dp) || dv == 0.0f || dp == 0.0f)
            fail("the view and projection matrices must be finite and invertible");
        return;
    }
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
